"""Citations of the model, lab-test and parameter pages (doc/physics.md, doc/lab-procedures.md,
doc/parameter-sets.md) in every tracked file: none points outside the repository, each names a page
that exists under doc/, and every "PAGE section N" (also "sections N and M", "sections N-M",
"PAGE §N") names a numbered section heading ("## N. ...") of that page. Findings of the
parametric study ("targets.md findings 6 and 8", "Finding 7 (targets.md)") must be items of
the numbered list of doc/targets.md. No LAMMPS needed."""
import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGES = ("physics", "lab-procedures", "parameter-sets")
OUTSIDE = ("shared" + "/spec",)     # where the pages lived before they were ours
# the file names of the specification the pages replace: a citation of one is of a file
# that is not in the repository
SPEC_NAMES = re.compile(r"(?<![\w-])(?:" + "|".join(("mo" + "del", "lab-" + "tests", "tar" + "gets")) +
                        r")\.md(?!\w)")

# a citation: an optional path prefix and one of the page names
CITE = re.compile(r"(?<![\w./-])((?:\.{1,2}/)*(?:[\w.-]+/)*)(" + "|".join(PAGES) + r")\.md(?!\w)")
NUMS = r"§?\d+(?:\s*(?:,|and|-|–|to)\s*§?\d+)*"
SECTION_AFTER = re.compile(r"[`\s,;:(]*(?:sections?|§)\s*(" + NUMS + ")")
FINDING_AFTER = re.compile(r"[`\s,;:(]*findings?\s+(" + NUMS + ")", re.I)
FINDING_BEFORE = re.compile(r"(?:finding|parametric study)\s+(\d+)\s*\(\s*$", re.I)
# comment leaders that may continue a citation on the next line
LEADER = re.compile(r"\n[ \t]*(?:#|//|\*|;)?[ \t]*")
HEADING = re.compile(r"^#{2,}\s+(\d+)\.\s", re.M)


def numbers(spec):
    """'2 and 7' -> [2, 7]; '3-4' -> [3, 4]; '§1, §2, §5' -> [1, 2, 5]."""
    out = []
    for part in re.split(r"\s*(?:,|and)\s*", spec.replace("§", "")):
        m = re.fullmatch(r"(\d+)\s*(?:-|–|to)\s*(\d+)", part)
        if m:
            out += list(range(int(m.group(1)), int(m.group(2)) + 1))
        elif part.strip().isdigit():
            out.append(int(part))
    return out


def sections(page_text):
    return {int(n) for n in HEADING.findall(page_text)}


def findings(targets_text):
    """The numbered items of the findings section of doc/parameter-sets.md."""
    m = re.search(r"^## \d+\. Findings.*?(?=^## |\Z)", targets_text, re.M | re.S)
    return {int(n) for n in re.findall(r"^(\d+)\. ", m.group(0), re.M)} if m else set()


def tracked_texts(root):
    try:
        names = subprocess.run(["git", "ls-files", "-z"], cwd=root, capture_output=True,
                               check=True).stdout.decode().split("\0")
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout: no list of tracked files")
    me = Path(__file__).resolve()
    for name in names:
        path = root / name
        if not name or not path.is_file() or path.resolve() == me:
            continue
        try:
            yield name, path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue      # binary (figures)


def citations(root):
    """(file, line, prefix, page, section numbers, finding numbers) of every citation."""
    for name, text in tracked_texts(root):
        for m in CITE.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            after = LEADER.sub(" ", text[m.end():m.end() + 200])
            s = SECTION_AFTER.match(after)
            f = FINDING_AFTER.match(after)
            b = FINDING_BEFORE.search(text[max(0, m.start() - 40):m.start()])
            fnums = (numbers(f.group(1)) if f else []) + ([int(b.group(1))] if b else [])
            yield (name, line, m.group(1), m.group(2), numbers(s.group(1)) if s else [],
                   fnums)


def check(root):
    """The list of problems (empty when every citation is sound)."""
    pages = {}
    for p in PAGES:
        f = root / "doc" / f"{p}.md"
        pages[p] = f.read_text(encoding="utf-8") if f.is_file() else None
    problems = []
    for name, text in tracked_texts(root):
        for bad in OUTSIDE:
            if bad in text:
                problems.append(f"{name}: '{bad}' points outside the repository")
        for m in SPEC_NAMES.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            problems.append(f"{name}:{line}: {m.group(0)} is the specification's file, not in "
                            f"the repository: cite a page under doc/")
    n = 0
    for name, line, prefix, page, secs, finds in citations(root):
        n += 1
        where = f"{name}:{line}: {prefix}{page}.md"
        if prefix not in ("", "doc/"):
            problems.append(f"{where}: cite it as doc/{page}.md")
        if pages[page] is None:
            problems.append(f"{where}: doc/{page}.md does not exist")
            continue
        missing = sorted(set(secs) - sections(pages[page]))
        if missing:
            problems.append(f"{where}: no section {missing} in doc/{page}.md")
        if finds:
            known = findings(pages["parameter-sets"] or "") if page == "parameter-sets" else set()
            if sorted(set(finds) - known):
                problems.append(f"{where}: no finding {sorted(set(finds) - known)} in "
                                f"doc/parameter-sets.md")
    return problems, n


def test_numbers():
    assert numbers("2 and 7") == [2, 7]
    assert numbers("3-4") == [3, 4]
    assert numbers("§1, §2, §5") == [1, 2, 5]
    assert numbers("1-9") == list(range(1, 10))


def test_pages_keep_their_section_numbers():
    for page, want in (("physics", range(1, 10)), ("lab-procedures", range(1, 6)),
                       ("parameter-sets", range(1, 5))):
        text = (ROOT / "doc" / f"{page}.md").read_text(encoding="utf-8")
        assert sections(text) == set(want), page
    assert findings((ROOT / "doc" / "parameter-sets.md").read_text(encoding="utf-8")) == \
        set(range(1, 10))


def test_every_citation_is_inside_the_repository_and_exists():
    problems, n = check(ROOT)
    assert n > 50, f"only {n} citations found: is the pattern still right?"
    assert not problems, "\n".join(problems)


def test_the_check_catches_bad_citations(tmp_path):
    """A copy of the pages with one citation of each kind of error: all four are reported."""
    subprocess.run(["git", "init", "-q"], cwd=tmp_path, check=True)
    (tmp_path / "doc").mkdir()
    for p in PAGES:
        (tmp_path / "doc" / f"{p}.md").write_text((ROOT / "doc" / f"{p}.md").read_text())
    (tmp_path / "a.py").write_text("# see ../shared" + "/spec/physics.md section 2\n"
                                   "# doc/physics.md\n# section 12\n"
                                   "# doc/lab-procedures.md sections 4-6\n"
                                   "# Finding 11 (doc/parameter-sets.md)\n"
                                   "# doc/physics.md section 9, step 5; lab-procedures.md §1\n"
                                   "# the old name: model.md section 2\n")
    subprocess.run(["git", "add", "-A"], cwd=tmp_path, check=True)
    problems, n = check(tmp_path)
    text = "\n".join(problems)
    assert n == 6 + sum(len(CITE.findall((ROOT / "doc" / f"{p}.md").read_text()))
                        for p in PAGES)
    assert "points outside the repository" in text and "cite it as doc/physics.md" in text
    assert "no section [12] in doc/physics.md" in text
    assert "no section [6] in doc/lab-procedures.md" in text
    assert "no finding [11]" in text
    assert "model.md is the specification's file" in text
    assert len(problems) == 6, text
    (tmp_path / "doc" / "lab-procedures.md").unlink()
    problems, _ = check(tmp_path)
    assert "doc/lab-procedures.md does not exist" in "\n".join(problems)
