#!/usr/bin/env python3
"""The QoS contract of the topic table (runtime/topics.h, printed by topic_table) against the
Fast DDS profiles of a deploy/qos file: each topic's writer and reader profile exists and says
what the contract says (reliability, durability, history and its depth, ownership, writer
liveliness). One line per disagreement, naming the file, profile and element; exit 1 if any.

    topic_qos.py TOPIC_TABLE_BINARY QOS_XML [QOS_XML ...]
"""
import json
import subprocess
import sys
import xml.etree.ElementTree as ET

NS = "{http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles}"


def find(node, path):
    """The element at `path` (slash-separated), with or without the profiles' namespace."""
    for ns in ("", NS):
        found = node.find("/".join(ns + p for p in path.split("/")))
        if found is not None:
            return found
    return None


def text(node, path, default=None):
    found = find(node, path)
    return found.text.strip() if found is not None and found.text else default


def profiles(root, kind):
    out = {}
    for ns in ("", NS):
        for p in root.iter(ns + kind):
            out[p.get("profile_name")] = p
    return out


def check(xml_path, table):
    root = ET.parse(xml_path).getroot()
    writers = profiles(root, "data_writer")
    readers = profiles(root, "data_reader")
    problems = []

    def expect(where, what, got, want):
        if got != want:
            problems.append(f"{xml_path}: {where}: {what} is {got!r}, the topic table says {want!r}")

    for t in table:
        for side, named, found in (("writer", t["writer_profile"], writers),
                                   ("reader", t["reader_profile"], readers)):
            where = f"topic {t['name']}, data_{side} profile '{named}'"
            p = found.get(named)
            if p is None:
                problems.append(f"{xml_path}: {where}: no such profile")
                continue
            expect(where, "qos/reliability/kind", text(p, "qos/reliability/kind", "RELIABLE"
                   if side == "writer" else "BEST_EFFORT"), "RELIABLE")
            expect(where, "qos/durability/kind", text(p, "qos/durability/kind", "VOLATILE"),
                   "TRANSIENT_LOCAL" if t["transient"] else "VOLATILE")
            expect(where, "qos/ownership/kind", text(p, "qos/ownership/kind", "SHARED"),
                   "EXCLUSIVE" if t["exclusive"] else "SHARED")
            expect(where, "qos/liveliness/kind", text(p, "qos/liveliness/kind", "AUTOMATIC"),
                   "MANUAL_BY_TOPIC" if t["liveliness"] else "AUTOMATIC")
            kind = text(p, "topic/historyQos/kind", "KEEP_LAST")
            expect(where, "topic/historyQos/kind", kind, "KEEP_ALL" if t["keep_all"] else "KEEP_LAST")
            depth = t["writer_depth"] if side == "writer" else t["reader_depth"]
            if t["keep_all"]:
                got = text(p, "topic/resourceLimitsQos/max_samples")
                expect(where, "topic/resourceLimitsQos/max_samples",
                       int(got) if got is not None else None, depth)
            else:
                got = text(p, "topic/historyQos/depth", "1")
                expect(where, "topic/historyQos/depth", int(got), depth)
    return problems


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    table = json.loads(subprocess.run([sys.argv[1]], check=True, capture_output=True,
                                      text=True).stdout)
    problems = []
    for xml_path in sys.argv[2:]:
        problems += check(xml_path, table)
    for p in problems:
        print(p)
    print(f"topic_qos: {len(table)} topics against {len(sys.argv) - 2} file(s): "
          f"{len(problems)} disagreement(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
