#!/usr/bin/env python3
"""Summarises CTest JUnit reports (ctest --output-junit FILE): one line per skipped test with the
reason its GoogleTest skip gave, and a last line 'tests: N passed, N failed, N skipped'.

Usage: scripts/test_summary.py REPORT.xml [REPORT.xml ...]   (each labelled by its file name)
A CTest entry counts once per report; a binary that passed with some of its GoogleTest cases
skipped is listed too (its cases, not the entry, were skipped)."""
import re
import sys
import xml.etree.ElementTree as ET

SKIP_LINE = re.compile(r"^\[  SKIPPED \] (\S+)")


def skip_reasons(output):
    """(case, reason) for each GTEST_SKIP in a GoogleTest binary's output."""
    lines = output.splitlines()
    found, reason = [], []
    for i, line in enumerate(lines):
        if line.endswith(": Skipped"):
            reason = []
            for follow in lines[i + 1:]:
                if not follow.strip() or follow.startswith("["):
                    break
                reason.append(follow.strip())
        m = SKIP_LINE.match(line)
        if m and "." in m.group(1):  # not the closing "[  SKIPPED ] 1 test, listed below:"
            found.append((m.group(1), " ".join(reason) or "no reason given"))
            reason = []
    seen, out = set(), []
    for case, why in found:  # GoogleTest repeats the skipped cases in its closing list
        if case not in seen:
            seen.add(case)
            out.append((case, why))
    return out


def main(paths):
    passed = failed = skipped = 0
    notes = []
    for path in paths:
        label = path.rsplit("/", 1)[-1].removesuffix(".xml")
        try:
            root = ET.parse(path).getroot()
        except (OSError, ET.ParseError) as e:
            print(f"test_summary: {path}: {e}", file=sys.stderr)
            failed += 1
            continue
        for case in root.iter("testcase"):
            name = case.get("name")
            output = "".join(t.text or "" for t in case.iter("system-out"))
            if case.find("failure") is not None or case.find("error") is not None:
                failed += 1
                notes.append(f"  FAILED  [{label}] {name}")
                continue
            if case.find("skipped") is not None or case.get("status") in ("notrun", "disabled"):
                skipped += 1
                reasons = skip_reasons(output) or [("", (case.find("skipped").get("message")
                                                         if case.find("skipped") is not None else "not run"))]
                for c, why in reasons:
                    notes.append(f"  skipped [{label}] {name}{' ' + c if c else ''}: {why}")
                continue
            passed += 1
            for c, why in skip_reasons(output):
                notes.append(f"  skipped case [{label}] {name} {c} (the entry passed): {why}")
    for n in notes:
        print(n)
    print(f"tests: {passed} passed, {failed} failed, {skipped} skipped")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
