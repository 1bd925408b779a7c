"""Small Markdown readers shared by the documentation tests: fenced blocks, headings and their
GitHub anchors, links and code spans. Only what README.md and docs/*.md use (CommonMark's
backtick and tilde fences, ATX headings, inline links and images, HTML href/src)."""
import re

FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})\s*([^`\s]*)")
ATX = re.compile(r"^ {0,3}(#{1,6})(?:[ \t]+(.*?))?(?:[ \t]+#+)?[ \t]*$")
# [text](dest "title") and ![alt](dest); text may hold one level of brackets (an image in a link).
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*<?([^()\s>]*)>?(?:\s+(?:\"[^\"]*\"|'[^']*'))?\s*\)")
REFERENCE = re.compile(r"^ {0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s|$)")
HTML_ATTR = re.compile(r"""<[a-zA-Z][^>]*?\s(?:href|src)\s*=\s*["']([^"']+)["']""")
CODE_SPAN = re.compile(r"(`+)(.+?)(?<!`)\1(?!`)")


def split_lines(text):
    """Yields (line_number, line, fence_info): fence_info is None outside fenced blocks, else the
    info string of the block the line is inside (fence lines themselves are inside)."""
    fence = None
    info = None
    for number, line in enumerate(text.splitlines(), 1):
        match = FENCE.match(line)
        if fence is None and match:
            fence, info = match.group(1), match.group(2)
            yield number, line, info
            continue
        if fence is not None:
            yield number, line, info
            if match and match.group(1)[0] == fence[0] and len(match.group(1)) >= len(fence) \
                    and not match.group(2):
                fence = None
            continue
        yield number, line, None


def fenced_blocks(text):
    """[(info, first_line_number, [lines])] of every fenced block, fences excluded."""
    blocks = []
    current = None
    for number, line, info in split_lines(text):
        if info is None:
            current = None
            continue
        if current is None:
            current = (info, number + 1, [])
            blocks.append(current)
            continue
        match = FENCE.match(line)
        if match and not match.group(2) and line.strip()[0] in "`~":
            current = None  # the closing fence
            continue
        current[2].append(line)
    return blocks


def strip_code_spans(line):
    return CODE_SPAN.sub(lambda m: " " * len(m.group(0)), line)


def heading_text(raw):
    """A heading's text as GitHub renders it: code spans' contents kept, links as their text,
    emphasis markers and HTML tags dropped."""
    text = re.sub(r"!\[([^\]]*)\]\([^)]*\)", r"\1", raw)
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = re.sub(r"<[^>]+>", "", text)
    text = text.replace("`", "")
    text = re.sub(r"(\*+|(?<!\w)_+|_+(?!\w))", "", text)
    return text.strip()


def slug(text):
    """GitHub's anchor for a heading (github-slugger): lower case, every character that is not
    a letter, digit, space, hyphen or underscore dropped, each space a hyphen."""
    text = text.lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def headings(text):
    """[(line_number, level, text)] outside fenced blocks."""
    found = []
    for number, line, info in split_lines(text):
        if info is not None:
            continue
        match = ATX.match(line)
        if match:
            found.append((number, len(match.group(1)), heading_text(match.group(2) or "")))
    return found


def anchors(text):
    """Every anchor of a file: its headings' slugs, duplicates numbered -1, -2, ... as GitHub
    does, and the ids and names of HTML anchors."""
    seen = {}
    result = set()
    for _, _, title in headings(text):
        base = slug(title)
        if base in seen:
            seen[base] += 1
            result.add(f"{base}-{seen[base]}")
        else:
            seen[base] = 0
            result.add(base)
    for number, line, info in split_lines(text):
        if info is None:
            result.update(re.findall(r"""<a\s[^>]*(?:id|name)\s*=\s*["']([^"']+)["']""", line))
    return result


def links(text):
    """[(line_number, destination)] of every link and image outside code."""
    found = []
    for number, line, info in split_lines(text):
        if info is not None:
            continue
        plain = strip_code_spans(line)
        for pattern in (LINK, HTML_ATTR):
            for match in pattern.finditer(plain):
                found.append((number, match.group(1)))
        match = REFERENCE.match(plain)
        if match:
            found.append((number, match.group(1)))
    return found


def code_spans(text):
    """[(line_number, content)] of every code span outside fenced blocks."""
    found = []
    for number, line, info in split_lines(text):
        if info is None:
            for match in CODE_SPAN.finditer(line):
                found.append((number, match.group(2).strip()))
    return found


def section(text, title_prefix, level=2):
    """The lines of the section whose heading (of `level`) starts with title_prefix, up to the
    next heading of that level or higher; None when there is none."""
    lines = text.splitlines()
    start = None
    for number, heading_level, title in headings(text):
        if start is None and heading_level == level and title.startswith(title_prefix):
            start = number
        elif start is not None and heading_level <= level:
            return "\n".join(lines[start:number - 1])
    return None if start is None else "\n".join(lines[start:])
