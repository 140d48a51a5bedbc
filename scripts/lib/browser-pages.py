#!/usr/bin/env python3
"""Opens pages in one headless chromium, driven over its DevTools pipe (scripts/check-pages-in-browser).

    browser-pages.py BROWSER OUT NAME=PATH...

Each page is loaded at each width (1280 and 390 px, 2400 px tall, scroll bars hidden): every console
message, uncaught exception and log entry (a resource that failed to load) while it is open is a
failure named for that page and width; so is a page wider than the window, or a table box (.table)
or a <pre> whose content is wider than the box. The screenshot of each is OUT/NAME-WIDTH.png.
Exit 0: all pages pass; 1: some fail; 2: the browser could not be driven. Standard library only.
"""
import base64
import json
import os
import select
import subprocess
import sys
import time

WIDTHS = (1280, 390)
HEIGHT = 2400
BUDGET_MS = 3000  # virtual time each page runs after its load, before it is measured
TIMEOUT_S = 60    # real time one command may take

# What the widths check measures, in the page: its scroll width against the window's, and each box
# whose content is wider than the box (tag, content and box width, first header).
PROBE = r"""(() => {
  const d = document.documentElement;
  const boxes = [...document.querySelectorAll('.table,pre')];
  const wide = boxes.filter(e => e.scrollWidth > e.clientWidth).map(e =>
    e.tagName + ':' + e.scrollWidth + '/' + e.clientWidth + ':' +
    (e.querySelector('th') || e).textContent.slice(0, 24).replace(/[^A-Za-z0-9 ]/g, '_'));
  return {scroll: d.scrollWidth, client: d.clientWidth, boxes: boxes.length, wide: wide};
})()"""


class Browser:
    """One chromium, commands and events as NUL-terminated JSON on its fds 3 (in) and 4 (out)."""

    def __init__(self, path, log):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()

        def plumb():
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        self.process = subprocess.Popen(
            [path, '--headless=new', '--no-sandbox', '--disable-gpu', '--hide-scrollbars',
             '--remote-debugging-pipe', f'--window-size={WIDTHS[0]},{HEIGHT}', 'about:blank'],
            stdin=subprocess.DEVNULL, stdout=log, stderr=log, preexec_fn=plumb, pass_fds=(3, 4))
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b''
        self.events = []
        self.next_id = 0
        self.session = None

    def send(self, method, **params):
        """Sends a command and returns its result; events that arrive meanwhile are kept."""
        self.next_id += 1
        message = {'id': self.next_id, 'method': method, 'params': params}
        if self.session:
            message['sessionId'] = self.session
        os.write(self.to_browser, json.dumps(message).encode() + b'\0')
        while True:
            reply = self.receive()
            if reply.get('id') == self.next_id:
                if 'error' in reply:
                    raise RuntimeError(f'{method}: {reply["error"]}')
                return reply['result']
            self.events.append(reply)

    def wait_for(self, method):
        """Waits for the event METHOD; the events before it are kept."""
        while True:
            for i, event in enumerate(self.events):
                if event.get('method') == method:
                    del self.events[i]
                    return event
            self.events.append(self.receive())

    def receive(self):
        deadline = time.monotonic() + TIMEOUT_S
        while b'\0' not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self.from_browser], [], [], left)[0]:
                raise RuntimeError(f'no answer from the browser within {TIMEOUT_S} s')
            chunk = os.read(self.from_browser, 1 << 20)
            if not chunk:
                raise RuntimeError('the browser closed its pipe')
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b'\0', 1)
        return json.loads(message)

    def close(self):
        try:
            self.session = None
            self.send('Browser.close')
        except RuntimeError:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()


def console_messages(events):
    """The console messages, uncaught exceptions and log entries among EVENTS, one line each."""
    lines = []
    for event in events:
        method, params = event.get('method'), event.get('params', {})
        if method == 'Runtime.consoleAPICalled':
            text = ' '.join(str(a.get('value', a.get('description', ''))) for a in params.get('args', []))
            lines.append(f'console.{params.get("type")}: {text}')
        elif method == 'Runtime.exceptionThrown':
            details = params.get('exceptionDetails', {})
            text = details.get('exception', {}).get('description') or details.get('text')
            lines.append(f'Uncaught: {text} ({details.get("url", "")}:{details.get("lineNumber", "")})')
        elif method == 'Log.entryAdded':
            entry = params.get('entry', {})
            lines.append(f'{entry.get("source")} {entry.get("level")}: {entry.get("text")} {entry.get("url", "")}')
    return lines


def load(browser, url):
    browser.send('Page.navigate', url=url)
    browser.wait_for('Page.loadEventFired')


def check(browser, name, path, width, out):
    """Loads PATH at WIDTH; returns its failures (printing what it measured)."""
    browser.send('Emulation.setDeviceMetricsOverride', width=width, height=HEIGHT, deviceScaleFactor=1,
                 mobile=False)  # on the blank page: the page to check loads at its width
    browser.events.clear()
    load(browser, 'file://' + path)
    browser.send('Emulation.setVirtualTimePolicy', policy='pauseIfNetworkFetchesPending', budget=BUDGET_MS)
    browser.wait_for('Emulation.virtualTimeBudgetExpired')
    browser.send('Emulation.setVirtualTimePolicy', policy='advance')
    evaluated = browser.send('Runtime.evaluate', expression=PROBE, returnByValue=True)
    if 'exceptionDetails' in evaluated:
        raise RuntimeError(f'the widths probe failed: {evaluated["exceptionDetails"]}')
    probe = evaluated['result']['value']
    shot = browser.send('Page.captureScreenshot', format='png')
    with open(os.path.join(out, f'{name}-{width}.png'), 'wb') as file:
        file.write(base64.b64decode(shot['data']))
    load(browser, 'about:blank')  # what the page logs until it is left is its own
    failures = [f'{name} at {width} px: console: {line}' for line in console_messages(browser.events)]
    measured = (f'scroll-width={probe["scroll"]} client-width={probe["client"]} boxes={probe["boxes"]} '
                f'wide=[{", ".join(probe["wide"])}]')
    if probe['scroll'] > probe['client']:
        failures.append(f'{name} at {width} px: the page is {probe["scroll"]} px wide, the window '
                        f'{probe["client"]} px (cut off or sideways scroll)')
    elif probe['wide']:
        failures.append(f'{name} at {width} px: wider than their boxes (cut off or sideways scroll): '
                        f'{", ".join(probe["wide"])}')
    print(f'measured {name} at {width} px: {measured}')
    return failures


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    browser_path, out, pages = argv[1], argv[2], [a.split('=', 1) for a in argv[3:]]
    with open(os.path.join(out, 'browser.log'), 'wb') as log:
        browser = Browser(browser_path, log)
        try:
            target = browser.send('Target.createTarget', url='about:blank')['targetId']
            browser.session = browser.send('Target.attachToTarget', targetId=target, flatten=True)['sessionId']
            for domain in ('Page', 'Runtime', 'Log'):
                browser.send(f'{domain}.enable')
            load(browser, 'about:blank')
            failures = []
            for name, path in pages:
                for width in WIDTHS:
                    failures += check(browser, name, path, width, out)
                print('looked at: ' + ' '.join(os.path.join(out, f'{name}-{w}.png') for w in WIDTHS))
        except (RuntimeError, KeyError) as error:
            print(f'FAIL: could not drive the browser: {error!r} (its log: {log.name})', file=sys.stderr)
            return 2
        finally:
            browser.close()
    for failure in failures:
        print(f'FAIL {failure}', file=sys.stderr)
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
