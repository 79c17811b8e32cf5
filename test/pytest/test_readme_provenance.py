"""Every number the README and the docs quote comes from a command they name
(the README's summaries also from a results page they link): each quoted
output (a fenced block that is not commands) starts with `$ COMMAND`, and each
table of measured numbers has, in the paragraph before it, a command in
backticks. The commands named exist: a script in tools/ or scripts/, or a
program built from src/programs/."""
import glob
import os
import re

import pytest

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
README = os.path.join(REPO, "README.md")
PAGES = [README] + sorted(glob.glob(os.path.join(REPO, "docs", "**", "*.md"), recursive=True))
COMMAND = re.compile(r"(bash tools/[\w.]+|scripts/\w+|\.ws/devel/lib/prismbot/\w+|prismbot_\w+|"
                     r"rostest prismbot [\w]+\.test)")
COMMAND_LINE = re.compile(r"^(\$ |\.ws/|scripts/|bash |roslaunch |rosrun |sudo |source |#)")


def blocks(lines):
    """(first line number, info string, body lines) of each fenced block."""
    out, start = [], None
    for i, line in enumerate(lines):
        if line.startswith("```"):
            if start is None:
                start, info = i, line[3:].strip()
            else:
                out.append((start, info, lines[start + 1:i]))
                start = None
    return out


def exists(command):
    name = command.split("/")[-1].split()[-1]
    if command.startswith("bash tools/"):
        return os.path.exists(os.path.join(REPO, "tools", name))
    if command.startswith("scripts/"):
        return os.path.exists(os.path.join(REPO, "scripts", name))
    if command.startswith("rostest "):
        return os.path.exists(os.path.join(REPO, "test", "rostest", name))
    return os.path.exists(os.path.join(REPO, "src", "programs", name + ".cpp"))


def name(page):
    return os.path.relpath(page, REPO)


@pytest.mark.parametrize("page", PAGES, ids=name)
def test_every_quoted_output_starts_with_the_command_that_printed_it(page):
    lines = open(page).read().splitlines()
    wrong = []
    for start, info, body in blocks(lines):
        # sh: commands; text: a diagram or a quoted file, each naming its own command
        if info in ("sh", "text", "yaml") or all(COMMAND_LINE.match(l) or not l.strip() for l in body):
            continue  # commands to run, not output
        first = body[0] if body else ""
        named = COMMAND.search(first) if first.startswith("$ ") else None
        if not named or not exists(named.group(1)):
            wrong.append("%s:%d: output without its `$ command` line: %r"
                         % (name(page), start + 1, first))
    assert not wrong, "\n".join(wrong)


@pytest.mark.parametrize("page", PAGES, ids=name)
def test_every_table_of_measurements_names_its_command(page):
    lines = open(page).read().splitlines()
    wrong = []
    i = 0
    while i < len(lines):
        if lines[i].startswith("|") and (i == 0 or not lines[i - 1].startswith("|")):
            end = i
            while end < len(lines) and lines[end].startswith("|"):
                end += 1
            table = lines[i:end]
            if any(re.search(r"\d\.\d\d", row) for row in table):
                before = lines[max(0, i - 15):i]
                paragraph = []
                for l in reversed(before):  # the text since the last block or table
                    if l.startswith(("|", "```", "#")):
                        break
                    paragraph.insert(0, l)
                named = [m for m in COMMAND.findall(" ".join(paragraph)) if exists(m)]
                if not named:
                    wrong.append("%s:%d: a table of numbers with no command before it"
                                 % (name(page), i + 1))
            i = end
        else:
            i += 1
    assert not wrong, "\n".join(wrong)


def test_the_readme_is_short_and_its_links_resolve():
    text = open(README).read()
    assert len(text.splitlines()) < 250
    for page in PAGES:
        here = os.path.dirname(page)
        for target in re.findall(r"\]\(([^)#]+)\)", open(page).read()):
            if "://" not in target:
                assert os.path.exists(os.path.join(here, target)), (name(page), target)


def test_every_results_page_says_its_command_commit_and_machine():
    for page in glob.glob(os.path.join(REPO, "docs", "results", "*.md")):
        text = open(page).read()
        assert COMMAND.search(text), (name(page), "no command")
        assert re.search(r"\b[0-9a-f]{7,40}\b", text), (name(page), "no commit")
        assert re.search(r"core|CPU|EPYC|machine", text), (name(page), "no machine")
