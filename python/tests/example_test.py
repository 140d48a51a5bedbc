"""examples/lecture14.py runs and prints the lecture's session: each result the lecture shows
appears as the toolbox prints it (4 decimals), in the session's order.

Usage: example_test.py EXAMPLE (with PYTHONPATH=build/python).
"""
import subprocess
import sys

# The lecture's results, in order: rne(qn), jtraj's last row, rne along it (row 5), friction,
# gravload, M11, C11, M_loaded11, the base wrench's f_z and the total mass.
EXPECTED_IN_ORDER = ["31.6399", "1.5708", "29.8883", "30.5332", "6.0351", "3.6594", "0.3607",
                     "4.8902", "253.6866", "25.8600"]

SESSION_COMMANDS = 18  # the lecture's distinct toolbox commands, mdl_puma560 to sum([p560.links.m])


def main():
    run = subprocess.run([sys.executable, sys.argv[1]], capture_output=True, text=True, check=False)
    if run.returncode != 0 or run.stderr:
        print(f"FAIL: exit {run.returncode}, stderr: {run.stderr}")
        return 1
    position = 0
    for number in EXPECTED_IN_ORDER:
        found = run.stdout.find(number, position)
        if found < 0:
            print(f"FAIL: {number} not printed after position {position}:\n{run.stdout}")
            return 1
        print(f"ok   {number}")
        position = found
    commands = sum(line.startswith(">> ") for line in run.stdout.splitlines())
    if commands < SESSION_COMMANDS:
        print(f"FAIL: {commands} commands echoed, the session has {SESSION_COMMANDS}")
        return 1
    print(f"ok   {commands} commands echoed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
