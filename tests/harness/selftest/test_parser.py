#!/usr/bin/env python3
"""Unit tests of the /*TEST*/ block parser of petsc_test.py (stdlib unittest)."""

import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

HARNESS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "petsc_test.py")
sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, os.path.dirname(HARNESS))
import petsc_test  # noqa: E402


class ParserTest(unittest.TestCase):
    def write(self, name, text):
        path = os.path.join(self.tmp.name, name)
        with open(path, "w") as f:
            f.write(textwrap.dedent(text))
        return path

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def list_rc(self, text, name="bad.test"):
        p = subprocess.run([sys.executable, HARNESS, "list", self.write(name, text)], capture_output=True, text=True)
        return p.returncode, p.stderr

    def test_loops_and_testset(self):
        path = self.write("plate_impact.cpp", """\
            int main() { return 0; }
            /*TEST
              build:
                requires: double
              test:
                suffix: conv   # a comment
                nsize: {{1 2}}
                args: -dt {{0.1 0.2}separate output} -x "a # b"
              testset:
                suffix: set
                args: -common 1 \\
                      -more 3
                timeoutfactor: 2
                test:
                  suffix: a
                test:
                  suffix: b
                  args: -b 2
                  requires: cuda
                  output_file: other.out
            TEST*/
            """)
        got = {i["name"]: i for i in petsc_test.expand(path)}
        self.assertEqual(list(got), ["plate_impact_conv-nsize1-dt0.1", "plate_impact_conv-nsize1-dt0.2",
                                     "plate_impact_conv-nsize2-dt0.1", "plate_impact_conv-nsize2-dt0.2",
                                     "plate_impact_set_a", "plate_impact_set_b"])
        c = got["plate_impact_conv-nsize2-dt0.2"]
        self.assertEqual((c["nsize"], c["args"], c["requires"]), (2, '-dt 0.2 -x "a # b"', ["double"]))
        self.assertEqual(c["output_file"], "output/plate_impact_conv_dt-0.2.out")
        a, b = got["plate_impact_set_a"], got["plate_impact_set_b"]
        self.assertEqual((a["args"], a["output_file"], a["timeoutfactor"]), ("-common 1 -more 3", "output/plate_impact_set_a.out", 2.0))
        self.assertEqual((b["args"], b["requires"], b["output_file"]), ("-common 1 -more 3 -b 2", ["double", "cuda"], "other.out"))

    def test_testset_without_suffix(self):
        # The run files' use: a testset without a suffix keeps its tests' names and output files; nsize, filter,
        # diff_args and output_file are inherited, a test's own filter replaces the testset's, args are appended
        # (the testset's first), and a plain test: after a testset stands alone.
        path = self.write("runs.test", """\
            testset:
              args: -strict -leaks
              filter: grep check
              diff_args: -j
              output_file: output/shared.out
              test:
                suffix: a
                args: -x 1
              test:
                suffix: b
                nsize: {{1 2}}
                filter: grep -e check -e case
              test:
                suffix: c
                nsize: 3
                output_file: output/own.out
            test:
              suffix: d
              args: -y 2
            """)
        got = {i["name"]: i for i in petsc_test.expand(path)}
        self.assertEqual(list(got), ["runs_a", "runs_b-nsize1", "runs_b-nsize2", "runs_c", "runs_d"])
        a, b2, c, d = got["runs_a"], got["runs_b-nsize2"], got["runs_c"], got["runs_d"]
        self.assertEqual((a["args"], a["filter"], a["diff_args"], a["nsize"], a["output_file"]),
                         ("-strict -leaks -x 1", "grep check", "-j", 1, "output/shared.out"))
        self.assertEqual((b2["args"], b2["filter"], b2["nsize"], b2["output_file"]),
                         ("-strict -leaks", "grep -e check -e case", 2, "output/shared.out"))
        self.assertEqual((c["nsize"], c["output_file"], c["filter"]), (3, "output/own.out", "grep check"))
        self.assertEqual((d["args"], d["filter"], d["diff_args"], d["output_file"]), ("-y 2", "", "", "output/runs_d.out"))

    def test_plain_text_file_without_markers(self):
        path = self.write("high_velocity.test", "# a run\ntest:\n  suffix: 1\n  nsize: 4\n")
        [i] = petsc_test.expand(path)
        self.assertEqual((i["name"], i["nsize"], i["output_file"]), ("high_velocity_1", 4, "output/high_velocity_1.out"))

    def test_malformed_blocks_exit_2(self):
        for text in ["test:\n  args: -a 1\n",                      # missing suffix
                     "test:\n  suffix: a\n  not yaml\n",            # bad line
                     "test:\n  suffix: a\n  bogus: 1\n",            # unknown key
                     "testset:\n  suffix: s\n  test:\n    args: -x\n",  # subtest without suffix
                     "test:\n  suffix: a\n  suffix: b\n",           # key given twice
                     "test:\n  suffix: a\n  nsize: two\n",
                     "test:\n  suffix: a\ntest:\n  suffix: a\n",    # duplicate name
                     "  args: -x\n"]:
            rc, err = self.list_rc(text)
            self.assertEqual(rc, 2, text)
            self.assertEqual(len(err.strip().splitlines()), 1, err)
            self.assertIn("petsc_test: error: ", err)
        rc, err = self.list_rc("int x;\n", name="nothing.c")
        self.assertEqual(rc, 2)
        self.assertIn("no /*TEST", err)


if __name__ == "__main__":
    unittest.main()
