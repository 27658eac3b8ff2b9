"""The README's Python example runs as shown (where ../shared/data holds the MA-I grasp)."""

import re
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

DEMO = SOURCE_DIR / ".." / "shared" / "data" / "ma1" / "grasp-points.yaml"


@pytest.mark.skipif(not DEMO.exists(), reason=f"{DEMO} is absent")
def test_the_readme_example_runs():
    readme = (SOURCE_DIR / "README.md").read_text()
    section = readme[readme.index("## Python"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    run = subprocess.run([sys.executable, "-c", code], cwd=SOURCE_DIR, capture_output=True,
                         text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    assert len(lines) == 2 and all(line.startswith("True [") for line in lines)
