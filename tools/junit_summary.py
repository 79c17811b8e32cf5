#!/usr/bin/env python3
"""Counts the test cases in a folder of JUnit XML files (gtest, rostest, pytest)
and prints one line 'prismbot: N passed, N failed, N skipped'. Exits 1 when any
case failed or errored, or when no case ran at all. A rostest case whose test
node ran no test (a required node died and took the launch down before the
checker reported) counts as failed: rostest itself passes it."""
import argparse
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

# rostest's log line for a test node that left an empty result file.
EMPTY_RESULT = re.compile(r"test \[([^\]]+)\] results summary: \d+ errors, \d+ failures, 0 tests")


def tests_that_ran_nothing(root):
    """Names of the rostest cases (test<name>) in a rostest result whose node ran no test."""
    out = root.find("system-out")
    return {"test" + m.group(1) for m in EMPTY_RESULT.finditer(out.text or "")} if out is not None else set()


def why(case, lines=12):
    """The failure's message and the last lines of its text (the assertion), indented:
    enough for a CI log that keeps only this summary to say what failed."""
    out = []
    for child in case:
        if child.tag in ("failure", "error"):
            text = ((child.get("message") or "") + "\n" + (child.text or "")).strip()
            out += text.splitlines()[-lines:]
    return "\n".join("    " + l for l in out)


def count(folder):
    passed = failed = skipped = 0
    failures = []
    for path in sorted(glob.glob(os.path.join(folder, "**", "*.xml"), recursive=True)):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as e:
            failures.append("%s: unreadable result file (%s)" % (path, e))
            failed += 1
            continue
        empty = tests_that_ran_nothing(root)
        for case in root.iter("testcase"):
            kinds = {child.tag for child in case}
            name = "%s.%s" % (case.get("classname", "?"), case.get("name", "?"))
            if kinds & {"failure", "error"}:
                failed += 1
                failures.append("%s: %s\n%s" % (os.path.basename(path), name, why(case)))
            elif case.get("name") in empty:
                failed += 1
                failures.append("%s: %s ran no test (did a required node die?)" % (
                    os.path.basename(path), name))
            elif "skipped" in kinds:
                skipped += 1
            else:
                passed += 1
    return passed, failed, skipped, failures


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("folder", help="test results folder (build/test_results)")
    args = parser.parse_args()
    passed, failed, skipped, failures = count(args.folder)
    for f in failures:
        print("FAILED " + f)
    print("prismbot: %d passed, %d failed, %d skipped" % (passed, failed, skipped))
    sys.exit(0 if failed == 0 and passed > 0 else 1)


if __name__ == "__main__":
    main()
