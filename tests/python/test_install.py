"""`cmake --install` of the python component into a temporary prefix: the package imports from
PREFIX/<SUBGRADE_PYTHON_INSTALL_DIR> alone, without the build tree."""

import os
import subprocess
import sys

from conftest import BUILD_DIR


def test_import_from_install_prefix(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", str(BUILD_DIR), "--prefix", str(prefix),
                    "--component", "python"], check=True, capture_output=True)
    site = prefix / os.environ["SUBGRADE_PYTHON_INSTALL_DIR"]
    assert (site / "subgrade" / "__init__.py").exists()
    env = dict(os.environ, PYTHONPATH=str(site))
    code = ("import subgrade, os; print(subgrade.__file__); "
            "print(subgrade.Burgers(1e4, -1, 1e4, 1e3).model)")
    p = subprocess.run([sys.executable, "-c", code], env=env, cwd=str(tmp_path), check=True,
                       capture_output=True, text=True)
    path, model = p.stdout.split()
    assert path.startswith(str(site))
    assert model == "zener"
