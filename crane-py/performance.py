"""docs/performance.md, where the Python benchmarks put their tables: one section per benchmark,
replaced in place (or appended) under its heading."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def write_section(heading: str, section: str) -> None:
    """Puts `section`, which starts with `heading`, into docs/performance.md in place of the
    section under that heading, or at the end if there is none."""
    path = ROOT / "docs" / "performance.md"
    text = path.read_text(encoding="utf-8")
    if heading in text:
        start = text.index(heading)
        following = text.find("\n## ", start + len(heading))
        text = text[:start] + section + (text[following:] if following >= 0 else "")
    else:
        text = text.rstrip("\n") + "\n\n" + section
    path.write_text(text, encoding="utf-8")
    print(f"wrote {path.relative_to(ROOT)}")
