#!/usr/bin/env python3
"""Test of tools/report/ss2d-report: a synthetic decision trace and proxy stats
in, the summary table and well-formed SVG plots out.

  report_tool_test.py PATH/TO/ss2d-report
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

REPORT = None
STAGES = ["validate", "queued", "world_update", "decide", "reply", "send_wait", "write", "total"]


def trace_line(cycle, team, unum, decide_us):
    record = {"t": 1765598400.0 + cycle * 0.1, "session": f"s{unum}", "match": "m1",
              "team": team, "unum": unum, "strategy": "chain", "cycle": cycle, "seq": cycle}
    for stage in STAGES:
        record[stage + "_us"] = 10
    record["decide_us"] = decide_us
    record["total_us"] = decide_us + 70
    record["nodes"] = 100 + cycle
    record["depth"] = 3
    return json.dumps(record)


class ReportToolTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.trace = os.path.join(self.dir.name, "trace.jsonl")
        with open(self.trace, "w") as f:
            for cycle in range(1, 101):
                # decide = cycle * 100 us: p50 5 ms, p99 9.9 ms, max 10 ms.
                f.write(trace_line(cycle, "A", 7, cycle * 100) + "\n")
                f.write(trace_line(cycle, "B", 1, 1000) + "\n")
        self.stats = os.path.join(self.dir.name, "A-1.json")
        with open(self.stats, "w") as f:
            json.dump({"decisions": 100, "brain_decisions": 98, "fallbacks": 2,
                       "round_trip_ms": {"p50": 1.5, "p95": 3.0, "p99": 4.25, "max": 9.0}}, f)

    def tearDown(self):
        self.dir.cleanup()

    def run_report(self, *args):
        return subprocess.run([sys.executable, REPORT, *args], capture_output=True, text=True,
                              timeout=120)

    def test_summary_and_plots(self):
        out = os.path.join(self.dir.name, "out")
        result = self.run_report("--out", out, self.trace, self.stats)
        self.assertEqual(result.returncode, 0, result.stderr)
        text = result.stdout
        self.assertIn("== m1/A: 100 decisions", text)
        self.assertIn("== m1/B: 100 decisions", text)
        decide_a = [l for l in text.splitlines() if l.startswith("decide")][0].split()
        self.assertEqual(decide_a[1:], ["100", "5.000", "9.500", "9.900", "10.000"])
        self.assertIn("A-1.json", text)
        self.assertIn("4.250", text)
        self.assertTrue(os.path.exists(os.path.join(out, "summary.txt")))
        for name in ("latency_histograms.svg", "latency_over_time.svg"):
            root = ET.parse(os.path.join(out, name)).getroot()
            self.assertTrue(root.tag.endswith("svg"), name)
            self.assertGreater(len(list(root)), 10, name)

    def test_search_summary_counts_only_decisions_with_a_search(self):
        trace = os.path.join(self.dir.name, "search.jsonl")
        with open(trace, "w") as f:
            for cycle in range(1, 101):
                record = json.loads(trace_line(cycle, "A", 7, 500))
                # Every 4th decision searched: 1..25 ms, nodes 10 * search ms.
                if cycle % 4 == 0:
                    record["search_us"] = cycle // 4 * 1000
                    record["nodes"] = cycle // 4 * 10
                else:
                    record["search_us"] = 0
                    record["nodes"] = 0
                f.write(json.dumps(record) + "\n")
        result = self.run_report(trace)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("-- on-ball search: 25 decisions", result.stdout)
        lines = result.stdout.splitlines()
        start = lines.index("-- on-ball search: 25 decisions")
        search = lines[start + 1].split()
        self.assertEqual(search[:2], ["search", "ms"])
        self.assertEqual(search[2:], ["25", "13.000", "24.000", "25.000", "25.000"])
        nodes = lines[start + 2].split()
        self.assertEqual(nodes, ["nodes", "25", "130", "240", "250", "250"])

    def test_no_search_section_without_search_time(self):
        result = self.run_report(self.trace)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertNotIn("on-ball search", result.stdout)

    def test_group_by_strategy(self):
        result = self.run_report("--by", "strategy", self.trace)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("== chain: 200 decisions", result.stdout)

    def test_bad_input_is_reported(self):
        bad = os.path.join(self.dir.name, "bad.jsonl")
        with open(bad, "w") as f:
            f.write("{not json\n")
        result = self.run_report(bad)
        self.assertEqual(result.returncode, 1)
        self.assertIn("not JSON", result.stderr)


if __name__ == "__main__":
    REPORT = sys.argv.pop(1)
    unittest.main()
