"""The Python module works from an installed prefix: `cmake --install` into a scratch prefix, then
the lecture test (lecture_test.py) imports dynlab from <prefix>/lib/python3/dist-packages only.

Usage: installed_test.py CMAKE BUILD_DIR PREFIX_DIR
"""
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    cmake, build, prefix = sys.argv[1:4]
    shutil.rmtree(prefix, ignore_errors=True)
    install = subprocess.run([cmake, "--install", build, "--prefix", prefix],
                             capture_output=True, text=True, check=False)
    if install.returncode != 0:
        print(f"FAIL: cmake --install exited {install.returncode}:\n{install.stdout}{install.stderr}")
        return 1
    site = os.path.join(prefix, "lib", "python3", "dist-packages")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "DYNLAB_MODELS_DIR")}
    env["PYTHONPATH"] = site
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    # From inside the prefix: `python -c` puts the working folder first on sys.path, and ctest's
    # is build/python, where the build tree's module lies.
    where = subprocess.run([sys.executable, "-c", "import dynlab; print(dynlab.__file__)"],
                           capture_output=True, text=True, env=env, cwd=prefix, check=False)
    if where.returncode != 0 or not where.stdout.strip().startswith(site):
        print(f"FAIL: dynlab not imported from {site}: {where.stdout}{where.stderr}")
        return 1
    print(f"ok   dynlab imported from {where.stdout.strip()}")
    test = subprocess.run([sys.executable, os.path.join(HERE, "lecture_test.py")], env=env, cwd=prefix, check=False)
    shutil.rmtree(prefix, ignore_errors=True)
    return test.returncode


if __name__ == "__main__":
    sys.exit(main())
