#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""layers.py - reads lib/'s dependency graph from the code and reports
its circles (docs/design.md, "The pipeline").

A file depends on another when it includes it, or when it calls (or
reads) a symbol that the other file alone defines.  Symbols come from
the built objects (nm), so macros and inline helpers are seen as the
compiler saw them.  Prints each circle (a strongly connected set of two
or more files) and the files over the line limit; exits 1 on any.

With --context HEADER it also counts the direct fields of struct
igl_context (a nested struct or union counts as one) and fails at 25 or
more.

usage: layers.py BUILD_LIB_DIR [--root DIR] [--max-lines N] [--context H] [--graph]
"""
import os, re, subprocess, sys

def main():
    args = sys.argv[1:]
    if not args:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    objdir = args[0]
    max_lines = 800
    graph = '--graph' in args
    if '--max-lines' in args:
        max_lines = int(args[args.index('--max-lines') + 1])
    top = 'lib'
    if '--root' in args:
        top = args[args.index('--root') + 1]
    srcs = []
    for root, _, files in os.walk(top):
        for f in files:
            if f.endswith(('.c', '.h', '.def')):
                srcs.append(os.path.join(root, f))
    srcs.sort()
    by_base = {}
    for s in srcs:
        by_base.setdefault(os.path.basename(s), []).append(s)
    edges = {s: set() for s in srcs}
    inc = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
    for s in srcs:
        text = open(s, encoding='utf-8', errors='replace').read()
        for name in inc.findall(text):
            cand = os.path.normpath(os.path.join(os.path.dirname(s), name))
            if cand in edges:
                edges[s].add(cand)
                continue
            cand = os.path.normpath(os.path.join(top, name))
            if cand in edges:
                edges[s].add(cand)
                continue
            for c in by_base.get(os.path.basename(name), []):
                if c != s:
                    edges[s].add(c)
    # symbols, from the objects
    defs, uses = {}, {}
    for s in srcs:
        if not s.endswith('.c'):
            continue
        obj = os.path.join(objdir, os.path.relpath(s, top))[:-2] + '.o'
        if not os.path.exists(obj):
            continue
        out = subprocess.run(['nm', obj], capture_output=True, text=True).stdout
        for line in out.splitlines():
            parts = line.split()
            if len(parts) == 2 and parts[0] == 'U':
                uses.setdefault(s, set()).add(parts[1])
            elif len(parts) == 3 and parts[1] in 'TDBRVWC':
                defs.setdefault(parts[2], set()).add(s)
    for s, syms in uses.items():
        for sym in syms:
            owners = defs.get(sym, set())
            if len(owners) == 1:
                o = next(iter(owners))
                if o != s:
                    edges[s].add(o)
    if graph:
        for s in srcs:
            for d in sorted(edges[s]):
                print(s, '->', d)
    # Tarjan's strongly connected components, iteratively
    index, low, onstack, stack, sccs = {}, {}, set(), [], []
    counter = [0]
    for root in srcs:
        if root in index:
            continue
        work = [(root, iter(sorted(edges[root])))]
        index[root] = low[root] = counter[0]; counter[0] += 1
        stack.append(root); onstack.add(root)
        while work:
            v, it = work[-1]
            advanced = False
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter[0]; counter[0] += 1
                    stack.append(w); onstack.add(w)
                    work.append((w, iter(sorted(edges[w]))))
                    advanced = True
                    break
                elif w in onstack:
                    low[v] = min(low[v], index[w])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop(); onstack.discard(w); comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    sccs.append(sorted(comp))
    bad = 0
    for comp in sccs:
        bad += 1
        print('circle of %d files:' % len(comp))
        for f in comp:
            inside = sorted(d for d in edges[f] if d in comp)
            print('  %s -> %s' % (f, ' '.join(inside)))
    for s in srcs:
        n = sum(1 for _ in open(s, encoding='utf-8', errors='replace'))
        if n > max_lines:
            bad += 1
            print('%s: %d lines (over %d)' % (s, n, max_lines))
    if '--context' in args:
        header = args[args.index('--context') + 1]
        n = context_fields(header)
        print('struct igl_context: %d direct fields' % n)
        if n < 0 or n >= 25:
            bad += 1
    print('%d files, %d circles, %d problems' % (len(srcs), len(sccs), bad))
    return 1 if bad else 0

def context_fields(header):
    """The members of struct igl_context at its top level, or -1."""
    text = open(header, encoding='utf-8').read()
    text = re.sub(r'/\*.*?\*/', ' ', text, flags=re.S)
    text = re.sub(r'//[^\n]*', ' ', text)
    m = re.search(r'struct\s+igl_context\s*\{', text)
    if not m:
        return -1
    depth, count, i = 1, 0, m.end()
    while i < len(text) and depth:
        ch = text[i]
        if ch == '{':
            depth += 1
        elif ch == '}':
            depth -= 1
        elif ch == ';' and depth == 1:
            # "int a, b;" declares two fields
            count += 1 + stmt_commas(text, i)
        i += 1
    return count if depth == 0 else -1

def stmt_commas(text, end):
    """Commas at the top level of the declaration ending at end."""
    start = max(text.rfind(';', 0, end), text.rfind('{', 0, end),
                text.rfind('}', 0, end)) + 1
    body, depth, n = text[start:end], 0, 0
    for ch in body:
        if ch in '([':
            depth += 1
        elif ch in ')]':
            depth -= 1
        elif ch == ',' and depth == 0:
            n += 1
    return n

if __name__ == '__main__':
    sys.exit(main())
