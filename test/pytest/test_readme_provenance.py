"""Every number the README quotes comes from a command it names: each quoted
output (a fenced block that is not commands) starts with `$ COMMAND`, and each
table of measured numbers has, in the paragraph before it, a command in
backticks. The commands named exist: a script in tools/ or scripts/, or a
program built from src/programs/."""
import os
import re

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
README = os.path.join(REPO, "README.md")
COMMAND = re.compile(r"(bash tools/[\w.]+|scripts/\w+|\.ws/devel/lib/prismbot/\w+|prismbot_\w+)")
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
    return os.path.exists(os.path.join(REPO, "src", "programs", name + ".cpp"))


def test_every_quoted_output_starts_with_the_command_that_printed_it():
    lines = open(README).read().splitlines()
    wrong = []
    for start, info, body in blocks(lines):
        if info == "sh" or all(COMMAND_LINE.match(l) or not l.strip() for l in body):
            continue  # commands to run, not output
        first = body[0] if body else ""
        named = COMMAND.search(first) if first.startswith("$ ") else None
        if not named or not exists(named.group(1)):
            wrong.append("README.md:%d: output without its `$ command` line: %r" % (start + 1, first))
    assert not wrong, "\n".join(wrong)


def test_every_table_of_measurements_names_its_command():
    lines = open(README).read().splitlines()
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
                    wrong.append("README.md:%d: a table of numbers with no command before it"
                                 % (i + 1))
            i = end
        else:
            i += 1
    assert not wrong, "\n".join(wrong)
