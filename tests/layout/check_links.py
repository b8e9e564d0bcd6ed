#!/usr/bin/env python3
"""The README and docs/ link only inside the repository.

Every Markdown link or image, and every HTML src or href, in README.md and docs/*.md must name a
file that exists in the checkout, by a path relative to the page that stays inside the
repository: no URL, no absolute path, no path that climbs out (as ../shared/ once did). The
lecture notes are cited by author and title, not linked.
"""
import pathlib
import re
import sys

LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HTML = re.compile(r"""(?:src|href)\s*=\s*["']([^"']+)["']""")
REFERENCE = re.compile(r"^\s*\[[^\]]+\]:\s*(\S+)", re.MULTILINE)


def targets(text):
    for pattern in (LINK, HTML, REFERENCE):
        for match in pattern.finditer(text):
            yield text.count("\n", 0, match.start()) + 1, match.group(1)


def prose(page):
    """The page without its code blocks and spans, which show commands, not links."""
    text = page.read_text(encoding="utf-8")
    text = re.sub(r"```.*?```", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.DOTALL)
    return re.sub(r"`[^`\n]*`", "``", text)


def problems(root, page):
    for line, target in targets(prose(page)):
        where = f"{page.relative_to(root)}:{line}: {target}"
        if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", target) or target.startswith("//"):
            yield f"{where}: links outside the repository (a URL)"
            continue
        path = target.split("#", 1)[0]
        if not path:
            continue  # an anchor on the same page
        if path.startswith("/"):
            yield f"{where}: an absolute path; give it relative to the page"
            continue
        resolved = (page.parent / path).resolve()
        if root not in resolved.parents and resolved != root:
            yield f"{where}: climbs out of the repository"
        elif not resolved.exists():
            yield f"{where}: no such file in the repository"


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    pages = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
    found = [p for page in pages for p in problems(root, page)]
    for problem in found:
        print(problem)
    checked = sum(1 for page in pages for _ in targets(prose(page)))
    print(f"{len(pages)} pages, {checked} links and images: {len(found)} problems")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
