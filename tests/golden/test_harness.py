#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Tests of the golden harness itself (run_golden.py, checks.py): the rules a
broken product must not slip through (tests/README.md).

  facts first     --update runs the checks first and writes nothing when one
                  fails; a case with no check fails
  empty masks     a check helper measuring an empty mask raises (the check
                  fails), it never returns a value that makes a clause hold
  Natron abort    exit 134 counts as rendered only when every frame's file is
                  complete
  Natron count    the natron mode fails when it compared fewer images than
                  layers x frames (here: a celfx whose `info` lists no layer)

Runs with the real celfx, celfx-idiff and bundles of the build tree:
  test_harness.py --celfx C --idiff I --plugin-path P --data D --natron N --out O
The Natron test reports SKIP in its output where natron-render is absent.
"""
import argparse
import contextlib
import io
import json
import os
import shutil
import stat
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import checks  # noqa: E402
import run_golden  # noqa: E402

ARGS = None
BLUR_CASE = os.path.join(HERE, "..", "..", "plugins", "Blur", "cases", "horse_proxy")


def write_exe(path, text):
    with open(path, "w") as f:
        f.write(text)
    os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)


def oiiotool(*argv):
    subprocess.run(["oiiotool", *argv], check=True, capture_output=True)


class Harness(unittest.TestCase):
    def setUp(self):
        self.dir = os.path.join(ARGS.out, self.id().rsplit(".", 1)[-1])
        shutil.rmtree(self.dir, ignore_errors=True)
        os.makedirs(self.dir)

    def case_copy(self, edit):
        """A copy of a real Blur case, its case.json changed by `edit`."""
        case = os.path.join(self.dir, "case")
        shutil.copytree(BLUR_CASE, case)
        with open(os.path.join(case, "case.json")) as f:
            c = json.load(f)
        edit(c)
        with open(os.path.join(case, "case.json"), "w") as f:
            json.dump(c, f)
        return case

    def golden(self, case, *extra):
        cmd = [sys.executable, os.path.join(HERE, "run_golden.py"), "--celfx", ARGS.celfx, "--idiff", ARGS.idiff,
               "--case", case, "--data", ARGS.data, "--out", os.path.join(self.dir, "out"),
               "--plugin-path", ARGS.plugin_path, *extra]
        r = subprocess.run(cmd, capture_output=True, text=True)
        return r.returncode, r.stdout + r.stderr

    def test_update_writes_nothing_when_a_check_fails(self):
        case = self.case_copy(lambda c: c["checks"].append({"what": "a fact that does not hold", "expect": "False"}))
        ref = os.path.join(case, "ref", "horse.exr")
        with open(ref, "wb") as f:
            f.write(b"the reference before --update")
        rc, said = self.golden(case, "--update")
        self.assertNotEqual(rc, 0, said)
        with open(ref, "rb") as f:
            self.assertEqual(f.read(), b"the reference before --update", "--update wrote a reference: " + said)
        self.assertIn("no reference written", said)

    def test_box_counts_rows_from_the_bottom_as_a_proxy_does(self):
        # A host's proxy boxes start at OFX's canonical origin, the bottom
        # left: on 5 rows at k = 4 the top row is the partial box, alone.
        import numpy as np
        a = np.arange(5.0)[:, None] * np.ones((1, 4))
        b = checks.box(a, 4)
        self.assertEqual(b.shape, (2, 1))
        self.assertEqual(b[0, 0], 0.0)          # row 0 (the top) alone
        self.assertEqual(b[1, 0], (1 + 2 + 3 + 4) / 4)

    def test_case_without_checks_fails(self):
        case = self.case_copy(lambda c: c.pop("checks", None))
        rc, said = self.golden(case)
        self.assertEqual(rc, 1, said)
        self.assertIn("states no check", said)

    def test_empty_mask_helpers_raise(self):
        # An image whose A is 0 everywhere and whose hair.A has ink in rows 3..5.
        out = os.path.join(self.dir, "x.exr")
        oiiotool("--pattern", "constant:color=0,0,0,0", "8x8", "4",
                  "--pattern", "constant:color=0,0,0,0", "8x8", "4",
                  "--fill:color=1,1,1,1", "8x3+0+3", "--chnames", "hair.R,hair.G,hair.B,hair.A",
                  "--chappend", "-d", "float", "-o", out)
        for expect in ["foot('x.exr') > -5", "top('x.exr') < 100", "len(rows(img('x.exr','A'))) >= 0",
                       "len(cols(img('x.exr','A'))) >= 0", "not centroid_x(img('x.exr','A')) > 3",
                       "not median_x(img('x.exr','A')) > 3", "grow(img('x.exr','A') > 0.5, 2).sum() >= 0",
                       "outline_distance(np.zeros((1, 2)), img('x.exr','A') > 0.5) >= 0"]:
            with self.subTest(expect=expect), contextlib.redirect_stdout(io.StringIO()) as said:
                held = checks.run_checks({"checks": [{"what": "on an empty mask", "expect": expect}]},
                                         self.dir, ARGS.data, self.dir)
                self.assertFalse(held, expect)
                self.assertIn("empty", said.getvalue())
        with contextlib.redirect_stdout(io.StringIO()):
            self.assertTrue(checks.run_checks({"checks": [{"what": "the hair layer's ink", "expect":
                                                           "top('x.exr', layer='hair') == 3 and "
                                                           "foot('x.exr', layer='hair') == 5"}]},
                                              self.dir, ARGS.data, self.dir))

    def fake_natron(self, truncate):
        """A natron-render that writes its frames as NatronRenderer's teardown
        race leaves them (then aborts: exit 134), whole or cut short."""
        frame = os.path.join(self.dir, "frame.exr")
        oiiotool("--pattern", "checker", "64x64", "4", "-d", "float", "--compression", "none", "-o", frame)
        render = os.path.join(self.dir, "natron-render")
        write_exe(render, f"""#!/usr/bin/env python3
import re, shutil, sys
out = sys.argv[-1]
first, last = map(int, sys.argv[sys.argv.index("--frames") + 1].split("-"))
for f in range(first, last + 1):
    path = re.sub("#+", "%04d" % f, out)
    shutil.copyfile({frame!r}, path)
    if {truncate!r} and f == last:
        open(path, "r+b").truncate(2000)
print("Write1 ==> Rendering finished")
print("QThread: Destroyed while thread is still running", file=sys.stderr)
print("natron-render: NatronRenderer exited 134", file=sys.stderr)
sys.exit(1)
""")
        return [render, "--frames", "1-3", "in.exr", os.path.join(self.dir, "out.####.exr")]

    def test_natron_abort_with_an_incomplete_frame_fails(self):
        with contextlib.redirect_stdout(io.StringIO()) as said:
            rendered, _ = run_golden.run_natron(self.fake_natron(truncate=True), None)
        self.assertFalse(rendered, said.getvalue())
        self.assertIn("exit 134, SIGABRT", said.getvalue())

    def test_natron_abort_with_complete_frames_counts_and_says_so(self):
        with contextlib.redirect_stdout(io.StringIO()) as said:
            rendered, _ = run_golden.run_natron(self.fake_natron(truncate=False), None)
        self.assertTrue(rendered, said.getvalue())
        self.assertIn("aborted (exit 134, SIGABRT)", said.getvalue())
        self.assertIn("all 3 frame file(s)", said.getvalue())

    def test_natron_abort_after_a_sequence_with_gaps_counts_the_frames_it_has(self):
        # A key sequence (files at frames 1 and 3 only) through Read -> Write:
        # Natron writes nothing at frame 2, then aborts while quitting.
        cmd = self.fake_natron(truncate=False)
        for f in (1, 3):
            shutil.copyfile(os.path.join(self.dir, "frame.exr"), os.path.join(self.dir, "in.%04d.exr" % f))
        cmd[-2] = os.path.join(self.dir, "in.####.exr")
        with open(cmd[0]) as f:
            script = f.read()
        with open(cmd[0], "w") as f:
            f.write(script.replace("for f in range(first, last + 1):",
                                   "for f in (first, last):  # the frames the input has"))
        with contextlib.redirect_stdout(io.StringIO()) as said:
            rendered, _ = run_golden.run_natron(cmd, None)
        self.assertTrue(rendered, said.getvalue())
        self.assertIn("all 2 frame file(s)", said.getvalue())
        # A frame the input has, left unwritten: fails.
        os.remove(os.path.join(self.dir, "out.0003.exr"))
        with open(cmd[0], "w") as f:
            f.write(script.replace("for f in range(first, last + 1):", "for f in (first,):"))
        with contextlib.redirect_stdout(io.StringIO()) as said:
            rendered, _ = run_golden.run_natron(cmd, None)
        self.assertFalse(rendered, said.getvalue())

    def test_natron_fails_when_it_compared_nothing(self):
        render = os.path.join(ARGS.natron, "natron-render")
        if not os.access(render, os.X_OK):
            print(f"SKIP test_natron_fails_when_it_compared_nothing: no natron-render in {ARGS.natron}")
            return
        # celfx itself, except that `info` lists no output layer (a changed
        # format the harness would no longer parse).
        celfx = os.path.join(self.dir, "celfx")
        write_exe(celfx, f"""#!/bin/sh
if [ "$1" = info ]; then "{ARGS.celfx}" "$@" | sed '/^Output layers:/,$d'; exit 0; fi
exec "{ARGS.celfx}" "$@"
""")
        case = os.path.join(self.dir, "case")
        os.makedirs(case)
        with open(os.path.join(case, "case.json"), "w") as f:
            json.dump({"description": "a small blur", "outputs": ["o.exr"], "checks": [],
                       "args": ["{data}/characters/tux_walk/walk-0.png", "--fx", "org.celfx.Blur", "size=2,2",
                                "-o", "{out}/o.exr"]}, f)
        r = subprocess.run([sys.executable, os.path.join(HERE, "run_golden.py"), "--celfx", celfx, "--idiff",
                            ARGS.idiff, "--case", case, "--data", ARGS.data, "--out", os.path.join(self.dir, "out"),
                            "--plugin-path", ARGS.plugin_path, "--host", "natron", "--natron", ARGS.natron],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("no output layer", r.stdout)


def main():
    global ARGS
    ap = argparse.ArgumentParser()
    for name in ("celfx", "idiff", "plugin-path", "data", "natron", "out"):
        ap.add_argument("--" + name, required=True)
    ARGS, rest = ap.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)


if __name__ == "__main__":
    main()
