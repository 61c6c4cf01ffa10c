"""Every relative link in the repo's Markdown (README, docs/, configs/, experiments/) points at a file that exists."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LINK = re.compile(r"\]\(([^)#\s]+)")


def test_relative_markdown_links_point_at_files_that_exist():
    pages = [ROOT / "README.md", *(ROOT / folder for folder in ("docs", "configs", "experiments"))]
    files = [p for page in pages for p in ([page] if page.is_file() else sorted(page.rglob("*.md")))]
    assert len(files) > 20  # the docs are there to check
    broken = [f"{page.relative_to(ROOT)} -> {target}" for page in files for target in LINK.findall(page.read_text())
              if "://" not in target and not target.startswith("mailto:") and not (page.parent / target).exists()]
    assert not broken, "links to files that do not exist: " + "; ".join(broken)
