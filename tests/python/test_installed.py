"""`cmake --install` puts the module where Debian's python3 finds it: under NILE_PREFIX (the
consumer tests' install) in NILE_PYTHON_DIR, which for the default prefix /usr/local is on that
python3's own search path, and the installed module loads and samples from there."""
import os
import pathlib
import subprocess
import sys

PREFIX = pathlib.Path(os.environ["NILE_PREFIX"])
FOLDER = os.environ["NILE_PYTHON_DIR"]


def test_the_default_prefix_folder_is_on_python3s_path():
    # A fresh interpreter, without this test's PYTHONPATH.
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    path = subprocess.run([sys.executable, "-c", "import sys; print('\\n'.join(sys.path))"],
                          capture_output=True, text=True, env=env, check=True).stdout.split("\n")
    assert f"/usr/local/{FOLDER}" in path


def test_the_installed_module_loads_and_samples():
    [module] = (PREFIX / FOLDER).glob("nile*.so")
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import nile; "
            "assert nile.__file__ == sys.argv[2], nile.__file__; "
            "print(nile.load('examples/specs/fig1.nile').samples('a', 2, 2).shape)")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    run = subprocess.run([sys.executable, "-c", code, str(PREFIX / FOLDER), str(module)],
                         capture_output=True, text=True, env=env)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "(2, 2, 16, 2)"
