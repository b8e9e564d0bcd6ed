#!/usr/bin/env python3
"""The README and docs/ link only inside the repository, and nothing names files it lacks.

Every Markdown link or image, and every HTML src or href, in README.md and docs/**/*.md must name a
file that exists in the checkout, by a path relative to the page that stays inside the
repository: no URL, no absolute path, no path that climbs out (as ../shared/ once did). A link
with an anchor (`notes.md#33-triangles-rakes`, or `#33-triangles-rakes` on the same page) must
name a heading of that page, as GitHub makes its anchors.

The lecture notes are cited by author and section ("Wright, Computer Graphics Notes, section
3.3"), never by a file name, and the design document the code once cited is not in the
repository: no file of the tree below may name either (docs/notes.md and docs/architecture.md
stand for them). The names are spelled in two halves here so that this file does not name them.
"""
import pathlib
import re
import sys

LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HTML = re.compile(r"""(?:src|href)\s*=\s*["']([^"']+)["']""")
REFERENCE = re.compile(r"^\s*\[[^\]]+\]:\s*(\S+)", re.MULTILINE)
HEADING = re.compile(r"^ {0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
HTML_ID = re.compile(r"""<[^>]*\b(?:id|name)\s*=\s*["']([^"']+)["']""")

# Files that are not in the repository and must not be named in it: the lecture notes' file and
# the old design document. Spelled in halves (see the docstring).
MISSING_NAMES = re.compile(
    "|".join([re.escape("computer-graphics" + "-notes"), r"(?<![\w-])" + re.escape("DESIGN" + ".md")]),
    re.IGNORECASE,
)
# Where the names may not appear: the top-level pages and every file under these folders.
SEARCHED_FILES = ["README.md"]
SEARCHED_FOLDERS = ["docs", "src", "reference", "gl", "tests", "scripts", "examples", "bench", "fuzz"]


def targets(text):
    for pattern in (LINK, HTML, REFERENCE):
        for match in pattern.finditer(text):
            yield text.count("\n", 0, match.start()) + 1, match.group(1)


def prose(page):
    """The page without its code blocks and spans, which show commands, not links."""
    text = page.read_text(encoding="utf-8")
    text = re.sub(r"```.*?```", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.DOTALL)
    return re.sub(r"`[^`\n]*`", "``", text)


def slug(heading):
    """The anchor GitHub gives a heading: its text lower case, without formatting and punctuation
    (letters, digits, spaces, '-' and '_' are kept), spaces turned into '-'."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link or image: its text
    text = re.sub(r"<[^>]+>", "", text)  # HTML tags
    text = text.replace("`", "").replace("*", "")
    text = re.sub(r"(?<![A-Za-z0-9])_+|_+(?![A-Za-z0-9])", "", text)  # _emphasis_
    text = re.sub(r"[^\w\- ]", "", text.lower())
    return text.replace(" ", "-")


def anchors(page):
    """Every anchor a page has: its headings' (outside code blocks; a repeated one gets -1, -2,
    ...) and its HTML ids and names."""
    found, counts, fenced = set(), {}, False
    for line in page.read_text(encoding="utf-8").splitlines():
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if fenced:
            continue
        heading = HEADING.match(line)
        if heading:
            base = slug(heading.group(2))
            n = counts.get(base, 0)
            counts[base] = n + 1
            found.add(base if n == 0 else f"{base}-{n}")
        found.update(HTML_ID.findall(line))
    return found


def problems(root, page):
    for line, target in targets(prose(page)):
        where = f"{page.relative_to(root)}:{line}: {target}"
        if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", target) or target.startswith("//"):
            yield f"{where}: links outside the repository (a URL)"
            continue
        path, _, anchor = target.partition("#")
        if path.startswith("/"):
            yield f"{where}: an absolute path; give it relative to the page"
            continue
        resolved = (page.parent / path).resolve() if path else page
        if root not in resolved.parents and resolved != root:
            yield f"{where}: climbs out of the repository"
        elif not resolved.exists():
            yield f"{where}: no such file in the repository"
        elif anchor and resolved.suffix == ".md" and anchor not in anchors(resolved):
            yield f"{where}: no heading of {resolved.relative_to(root)} has that anchor"


def searched(root):
    """The files the missing names are looked for in, but this one."""
    me = pathlib.Path(__file__).resolve()
    files = [root / name for name in SEARCHED_FILES]
    for folder in SEARCHED_FOLDERS:
        files += sorted(p for p in (root / folder).rglob("*") if p.is_file())
    for path in files:
        relative = path.relative_to(root)
        if path.resolve() == me or any(part.startswith(".") or part == "__pycache__"
                                       for part in relative.parts):
            continue
        if path.is_file():
            yield path


def names_of_missing_files(root):
    """file:line for every mention of a file that is not in the repository."""
    for path in searched(root):
        text = path.read_bytes().decode("utf-8", errors="replace")
        if not MISSING_NAMES.search(text):
            continue
        for number, line in enumerate(text.splitlines(), 1):
            match = MISSING_NAMES.search(line)
            if match:
                yield (f"{path.relative_to(root)}:{number}: names {match.group(0)}, which is not "
                       f"in the repository: {line.strip()[:120]}")


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    pages = [root / "README.md"] + sorted((root / "docs").rglob("*.md"))
    found = [p for page in pages for p in problems(root, page)]
    named = list(names_of_missing_files(root))
    for problem in found + named:
        print(problem)
    checked = sum(1 for page in pages for _ in targets(prose(page)))
    print(f"{len(pages)} pages, {checked} links and images: {len(found)} problems; "
          f"{len(named)} mentions of files not in the repository")
    return 1 if found or named else 0


if __name__ == "__main__":
    sys.exit(main())
