#!/usr/bin/env python3
"""Counts the test cases in a folder of JUnit XML files (gtest, rostest, pytest)
and prints one line 'prismbot: N passed, N failed, N skipped'. Exits 1 when any
case failed or errored, or when no case ran at all."""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET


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
        for case in root.iter("testcase"):
            kinds = {child.tag for child in case}
            name = "%s.%s" % (case.get("classname", "?"), case.get("name", "?"))
            if kinds & {"failure", "error"}:
                failed += 1
                failures.append("%s: %s" % (os.path.basename(path), name))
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
