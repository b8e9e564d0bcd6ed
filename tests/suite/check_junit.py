#!/usr/bin/env python3
"""An independent check of the suite's JUnit XML, read by python3's xml.etree.ElementTree.

Usage: check_junit.py FILE --tests N --failures F --errors E --skipped S [--attachment-exists]

Checks that FILE is well-formed XML whose root is <testsuites> with the given counts; that those
are the sums over its <testsuite>s, and each <testsuite>'s counts those of its <testcase>s
(<failure>, <error>, <skipped> children); that every <testcase> has its suite's name as its
classname, a name and a time in seconds, and every <failure> and <error> a message and a type.
With --attachment-exists, every [[ATTACHMENT|path]] of a <system-out> (Jenkins' attachments
plugin) names a file that exists (a relative path from the current folder), and there is one at
least. Prints one line per fault and exits 1, or a summary line and exits 0.
"""
import argparse
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

KINDS = ("tests", "failures", "errors", "skipped")


def counts_of(cases):
    return {
        "tests": len(cases),
        "failures": sum(len(c.findall("failure")) > 0 for c in cases),
        "errors": sum(len(c.findall("error")) > 0 for c in cases),
        "skipped": sum(len(c.findall("skipped")) > 0 for c in cases),
    }


def attribute_counts(element, where, faults):
    counts = {}
    for kind in KINDS:
        value = element.get(kind)
        if value is None or not value.isdigit():
            faults.append(f"{where}: {kind}={value!r} is not a count")
            counts[kind] = -1
        else:
            counts[kind] = int(value)
    return counts


def is_seconds(text):
    try:
        return text is not None and float(text) >= 0
    except ValueError:
        return False


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("file")
    for kind in KINDS:
        parser.add_argument("--" + kind, type=int, required=True)
    parser.add_argument("--attachment-exists", action="store_true")
    args = parser.parse_args()

    try:
        root = ElementTree.parse(args.file).getroot()
    except (ElementTree.ParseError, OSError) as e:
        print(f"{args.file}: not well-formed XML: {e}")
        return 1
    faults = []
    if root.tag != "testsuites":
        faults.append(f"the root is <{root.tag}>, not <testsuites>")
    total = attribute_counts(root, "<testsuites>", faults)
    for kind in KINDS:
        if total[kind] != getattr(args, kind):
            faults.append(f"<testsuites> {kind}={total[kind]}, expected {getattr(args, kind)}")
    if not is_seconds(root.get("time")):
        faults.append(f"<testsuites> time={root.get('time')!r} is not seconds")

    summed = dict.fromkeys(KINDS, 0)
    attachments = []
    for suite in root.findall("testsuite"):
        name = suite.get("name")
        where = f"<testsuite name={name!r}>"
        cases = suite.findall("testcase")
        said, found = attribute_counts(suite, where, faults), counts_of(cases)
        for kind in KINDS:
            summed[kind] += found[kind]
            if said[kind] != found[kind]:
                faults.append(f"{where} {kind}={said[kind]}, its testcases hold {found[kind]}")
        for case in cases:
            case_where = f"{where} <testcase name={case.get('name')!r}>"
            if case.get("classname") != name:
                faults.append(f"{case_where}: classname {case.get('classname')!r}")
            if not case.get("name"):
                faults.append(f"{case_where}: no name")
            if not is_seconds(case.get("time")):
                faults.append(f"{case_where}: time={case.get('time')!r} is not seconds")
            for tag in ("failure", "error"):
                for element in case.findall(tag):
                    if element.get("message") is None or not element.get("type"):
                        faults.append(f"{case_where}: <{tag}> without a message and a type")
            for out in case.findall("system-out"):
                attachments += re.findall(r"\[\[ATTACHMENT\|([^\]]+)\]\]", out.text or "")
    for kind in KINDS:
        if summed[kind] != total[kind]:
            faults.append(f"<testsuites> {kind}={total[kind]}, its testsuites hold {summed[kind]}")
    if args.attachment_exists:
        if not attachments:
            faults.append("no [[ATTACHMENT|...]] in any <system-out>")
        for path in attachments:
            if not os.path.isfile(path):
                faults.append(f"attachment {path} does not exist")

    for fault in faults:
        print(f"{args.file}: {fault}")
    if faults:
        return 1
    print(f"{args.file}: " + ", ".join(f"{total[k]} {k}" for k in KINDS) +
          f", {len(attachments)} attachments")
    return 0


if __name__ == "__main__":
    sys.exit(main())
