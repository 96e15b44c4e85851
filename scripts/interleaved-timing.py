#!/usr/bin/env python3
"""Times whole processes, interleaved: run 1 of each command, then run 2 of
each, and so on, so that a host whose speed drifts (shared cores) slows
every command alike. Prints, per command, the fastest and the median wall
time and the fastest, first-quartile and median CPU time (user + system of
the child, from wait4).

    scripts/interleaved-timing.py N 'CMD A' 'CMD B' ...

Each command is split on spaces (no quoting). Standard output goes to a
pipe that is read to its end (GNU grep stops early when it writes to
/dev/null); a command that fails stops the run. The figures are for
docs/benchmarks.md beside criterion's, not instead of them.
"""
import os
import subprocess
import sys
import time


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    n = int(sys.argv[1])
    cmds = [c.split() for c in sys.argv[2:]]
    walls = [[] for _ in cmds]
    cpus = [[] for _ in cmds]
    for _ in range(n):
        for k, cmd in enumerate(cmds):
            start = time.perf_counter()
            p = subprocess.Popen(cmd, stdout=subprocess.PIPE)
            p.stdout.read()
            _, status, usage = os.wait4(p.pid, 0)
            walls[k].append(time.perf_counter() - start)
            if status != 0:
                sys.exit(f"{' '.join(cmd)}: exit status {status}")
            cpus[k].append(usage.ru_utime + usage.ru_stime)
    for k, cmd in enumerate(cmds):
        w, c = sorted(walls[k]), sorted(cpus[k])
        ms = lambda s: f"{s * 1e3:8.2f}"
        print(
            f"wall min {ms(w[0])} med {ms(w[n // 2])} | "
            f"cpu min {ms(c[0])} q1 {ms(c[n // 4])} med {ms(c[n // 2])} ms  {' '.join(cmd)}"
        )


if __name__ == "__main__":
    main()
