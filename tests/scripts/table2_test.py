#!/usr/bin/env python3
"""scripts/table2 --from: several arena runs merged into one table (the first run that has a game wins; failed
games and mini-kernel games are not counted)."""

import csv
import importlib.machinery
import importlib.util
import os
import sys
import tempfile
import unittest
from pathlib import Path

SOURCE = Path(os.environ.get("RCRS_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def load_table2():
    loader = importlib.machinery.SourceFileLoader("table2_script", str(SOURCE / "scripts" / "table2"))
    spec = importlib.util.spec_from_loader("table2_script", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


FIELDS = ["scenario", "setting", "kernel", "team", "score", "ok"]


def write(path: Path, rows) -> Path:
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(FIELDS)
        w.writerows(rows)
    return path


class MergedRuns(unittest.TestCase):
    def setUp(self):
        self.t2 = load_table2()
        self.dir = tempfile.TemporaryDirectory()
        self.tmp = Path(self.dir.name)
        ours = [t for t, kind, _ in self.t2.TEAMS if kind == "ours"]
        # Run A: our planners re-played on two scenarios (one game failed), plus a sample game it played too.
        self.a = write(self.tmp / "a.csv",
                       [[sc, "fire", "real", t, f"{0.5 + i / 100:.3f}", "1"]
                        for sc in ("table2-301", "table2-302") for i, t in enumerate(ours)
                        if not (sc == "table2-302" and t == "dsa")]
                       + [["table2-302", "fire", "real", "dsa", "0.900", "0"],
                          ["table2-301", "fire", "real", "sample", "0.300", "1"]])
        # Run B, older: every team, including a sample score A overrides and a mini-kernel game.
        self.b = write(self.tmp / "b.csv",
                       [[sc, "fire", "real", t, "0.100", "1"]
                        for sc in ("table2-301", "table2-302") for t, _, _ in self.t2.TEAMS]
                       + [["table2-301", "fire", "mini", "sample", "0.990", "1"]])

    def tearDown(self):
        self.dir.cleanup()

    def test_the_first_run_that_has_a_game_wins(self):
        rows = self.t2.merge_rows([self.a, self.b])
        scores = self.t2.load_rows(rows)
        self.assertEqual(scores[("fire", "sample")]["table2-301"], 0.300)  # A's, not B's 0.100 or the mini 0.990
        self.assertEqual(scores[("fire", "sample")]["table2-302"], 0.100)  # only B has it
        self.assertEqual(scores[("fire", "dsa")]["table2-302"], 0.100)     # A's game failed: B's counts
        self.assertEqual(scores[("fire", "spatap_ext")]["table2-301"], 0.500)
        keys = [(r["scenario"], r["setting"], r["team"]) for r in rows]
        self.assertEqual(len(keys), len(set(keys)))
        self.assertEqual(len(keys), 2 * len(self.t2.TEAMS))

    def test_the_merged_table_names_every_source_and_counts_every_team(self):
        rows = self.t2.merge_rows([self.a, self.b])
        out = self.tmp / "table2.md"
        means = self.t2.write_markdown(self.t2.load_rows(rows), out, "`a.csv`, `b.csv`")
        self.assertAlmostEqual(means["fire"]["spatap_ext"], 0.500)
        self.assertAlmostEqual(means["fire"]["sample"], (0.300 + 0.100) / 2)
        text = out.read_text()
        self.assertIn("Source: `a.csv`, `b.csv`", text)
        self.assertIn("| table2-302 |", text)
        self.t2.write_rows(rows, self.tmp / "table2.csv")
        with (self.tmp / "table2.csv").open() as f:
            self.assertEqual(len(list(csv.DictReader(f))), len(rows))


if __name__ == "__main__":
    sys.exit(unittest.main())
