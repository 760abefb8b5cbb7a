#!/usr/bin/env python3
"""A driver of another author's log against the plant's inputs.csv: every step 0..N sent once,
each integrated exactly as sent (its delta, bit for bit through %.17g), and it did steer.
usage: sent_equals_inputs.py SENT INPUTS_CSV N NAME"""
import csv
import sys

sent_path, inputs_path, n, name = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
sent = {}
for line in open(sent_path):
    k, d = line.split()
    assert int(k) not in sent, ("sent twice", k)
    sent[int(k)] = float(d)
rows = list(csv.DictReader(open(inputs_path)))
assert len(rows) == n + 1, (len(rows), n)
assert sorted(sent) == list(range(n + 1)), "the driver did not send every step once"
for r in rows:
    assert float(r["delta"]) == sent[int(r["step"])], (r["step"], r["delta"], sent[int(r["step"])])
assert max(abs(v) for v in sent.values()) > 0.01, "the driver never steered"
print(f"{n + 1} commands of the {name}, each integrated as sent")
