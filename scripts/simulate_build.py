#!/usr/bin/env python3
"""Replays a build's measured compiles on N cores (results/build.md).

    scripts/simulate_build.py BUILD_DIR [N] [--make]

Reads BUILD_DIR/compile-times.tsv (scripts/time_compiles.sh; CPU s = user +
system of each compile, and of each link when CMAKE_CXX_LINKER_LAUNCHER was
the same script) and the build's dependency graph: with --make CMake's
CMakeFiles/Makefile2 (Makefiles: a target's compiles start only when every
target it depends on is built), otherwise build.ninja (Ninja: only the edges'
own inputs). A folder configured with the other generator from the same tree
gives the other graph. Static-library archives not in the log count 0.3 s,
links 1 s. Prints the list-scheduled wall time (the ready job that was
declared first starts first), the total work, work / N, the longest
dependency chain and its steps."""
import collections
import heapq
import os
import re
import sys

args = [a for a in sys.argv[1:] if not a.startswith('--')]
make = '--make' in sys.argv
build_dir = args[0]
tsv = args[1] if len(args) > 2 else os.path.join(build_dir, 'compile-times.tsv')
cores = int(args[-1]) if len(args) > 1 and args[-1].isdigit() else 2
LINK_EXE, LINK_LIB = 1.0, 0.3

cost = {}
for line in open(tsv):
    f = line.rstrip('\n').split('\t')
    if len(f) >= 5:
        cost[os.path.normpath(f[4])] = float(f[1]) + float(f[2])


def measured(path):
    p = os.path.normpath(path)
    for k, v in cost.items():
        if p.endswith(k) or k.endswith(p):
            return v
    return None


names, dur, preds = [], [], []


def add(name, d, p):
    names.append(name)
    dur.append(d)
    preds.append(set(p))
    return len(names) - 1


if not make:
    text = open(os.path.join(build_dir, 'build.ninja')).read().replace('$\n', ' ')
    edges = []
    for m in re.finditer(r'^build (.+?): (\S+)(.*)$', text, re.M):
        outs = [o for o in m.group(1).split() if o != '|']
        deps = [d for d in m.group(3).replace('||', ' | ').split() if d != '|']
        edges.append((outs, m.group(2), deps))
    producer = {o: i for i, (outs, _, _) in enumerate(edges) for o in outs}
    for outs, rule, deps in edges:
        d = 0.0
        if rule.startswith('CXX_COMPILER'):
            d = measured(outs[0]) or 0.0
        elif 'LINKER' in rule:
            d = measured(outs[0])
            if d is None:
                d = LINK_LIB if 'STATIC' in rule else LINK_EXE
        add(outs[0], d, [producer[x] for x in deps if x in producer])
else:
    mk = open(os.path.join(build_dir, 'CMakeFiles', 'Makefile2')).read()
    target_deps = collections.defaultdict(set)
    for a in re.findall(r'^(\S*CMakeFiles/[^/ ]+\.dir)/all:', mk, re.M):
        target_deps[a.split('/')[-1][:-4]]
    for a, b in re.findall(r'^(\S+CMakeFiles/[^/ ]+\.dir)/all: (\S+CMakeFiles/[^/ ]+\.dir)/all$',
                           mk, re.M):
        target_deps[a.split('/')[-1][:-4]].add(b.split('/')[-1][:-4])
    objects, links = collections.defaultdict(list), {}
    for k, v in cost.items():
        m = re.search(r'CMakeFiles/([^/]+)\.dir/', k)
        if m:
            objects[m.group(1)].append((k, v))
        else:
            base = os.path.basename(k)
            base = re.sub(r'^lib|\.(so|a)$|\.cpython.*$', '', base)
            links[base] = v
    order, seen = [], set()

    def visit(t):
        if t not in seen:
            seen.add(t)
            for d in sorted(target_deps[t]):
                visit(d)
            order.append(t)

    for t in sorted(target_deps):
        visit(t)
    done = {}
    for t in order:
        start = [done[d] for d in target_deps[t]]
        pch = [add(k, v, start) for k, v in objects[t] if k.endswith('.gch')]
        rest = [add(k, v, start + pch) for k, v in objects[t] if not k.endswith('.gch')]
        link = links.get(t)
        if link is None:
            link = 0.0 if not objects[t] else (LINK_LIB if t.startswith('optbench_') else LINK_EXE)
        done[t] = add(t + ' [link]', link, start + pch + rest)

n = len(dur)
succ = [[] for _ in range(n)]
for i, p in enumerate(preds):
    for j in p:
        succ[j].append(i)
tail = [0.0] * n
# Edges are added after their inputs in make mode; in ninja mode compute in
# reverse topological order.
indeg = [len(p) for p in preds]
topo, queue = [], [i for i in range(n) if indeg[i] == 0]
while queue:
    i = queue.pop()
    topo.append(i)
    for j in succ[i]:
        indeg[j] -= 1
        if indeg[j] == 0:
            queue.append(j)
for i in reversed(topo):
    tail[i] = dur[i] + max((tail[j] for j in succ[i]), default=0.0)

indeg = [len(p) for p in preds]
ready = [i for i in range(n) if indeg[i] == 0]
heapq.heapify(ready)
clock, running = 0.0, []
while ready or running:
    while ready and len(running) < cores:
        i = heapq.heappop(ready)
        heapq.heappush(running, (clock + dur[i], i))
    clock, i = heapq.heappop(running)
    for j in succ[i]:
        indeg[j] -= 1
        if indeg[j] == 0:
            heapq.heappush(ready, j)
work = sum(dur)
chain = max(tail)
print(f"{'make' if make else 'ninja'} -j{cores}: wall {clock:.1f} s, work {work:.1f} s, "
      f"work/{cores} {work / cores:.1f} s, longest chain {chain:.1f} s")
i = max(range(n), key=lambda k: tail[k])
while True:
    if dur[i] > 0.05:
        print(f"  {dur[i]:7.1f}  {names[i]}")
    if not succ[i]:
        break
    i = max(succ[i], key=lambda k: tail[k])
