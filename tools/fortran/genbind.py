#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""genbind.py - the IRIS GL FORTRAN binding, generated from include/irisgl.h.

Reads every IRISGL_API declaration and #define of the public header and
writes, as asked:

  --c FILE        C entry points for gfortran (lowercase name + '_', all
                  arguments by reference, one hidden size_t length per
                  CHARACTER argument, appended at the end)
  --fgl FILE      fgl.h: the constants as FORTRAN PARAMETERs and the type
                  of every FORTRAN function
  --fdevice FILE  fdevice.h: the constants of the devices section
  --list FILE     one line per C call: "cname<TAB>fortran name or -<TAB>
                  FORTRAN interface or the reason there is none"
  --coverage FILE fill the fortran column of docs/api-coverage.md
  --check-coverage FILE
                  exit 1 after one line per row whose fortran column is
                  not the binding's name ("-" where there is none)
  (FILE - is standard output)
  --check         exit 1 after one line per declaration that cannot be
                  bound automatically and has no entry in calls.tab, or
                  per constant name clash; the build never needs this

The rules follow the FORTRAN sections of the IRIS GL manual pages and
SGI's fgl.h/fdevice.h (docs/fortran.md): the FORTRAN name is the C name in
lower case cut to six characters, scalars of C type short, Angle,
Screencoord, Colorindex, Device and long are INTEGER*4, Scoord is
INTEGER*2, Boolean is LOGICAL, Coord and float REAL, double REAL*8; arrays
and pointers keep the C element size, except that C long elements (8 bytes
on LP64) are INTEGER*4 and copied; a String argument is CHARACTER*(*)
followed by its INTEGER*4 length.  tools/fortran/calls.tab gives what the
rules cannot: other names, sizes of long arrays, calls without a FORTRAN
form.  tools/fortran/names.tab gives SGI's six-character constant names
where SGI did not simply cut the C name.
"""

import argparse
import os
import re
import sys

sys.dont_write_bytecode = True      # nothing written into the source tree
from cheader import (ELEMENT, FTYPE, RETURN, SCALAR, TYPEDEFS, UNSIGNED_LONGS,
                     Param, Unbindable, constants, declarations, evaluate,
                     learn_typedefs, read_header)

HERE = os.path.dirname(os.path.abspath(__file__))

# ----------------------------------------------------------- the table --


class Entry:
    def __init__(self, cname, fname, opts, line):
        self.cname, self.fname, self.line = cname, fname, line
        self.skip = None
        self.size, self.strings, self.trim, self.raw = {}, set(), set(), set()
        self.outstr, self.extra, self.via = {}, None, None
        for o in opts:
            if o.startswith('skip:'):
                self.skip = o[5:].strip() or 'no FORTRAN form'
                break
            k, _, v = o.partition('=')
            if k == 'extra' and v:
                self.extra = v.replace('_', ' ')
                continue
            if k == 'via' and re.fullmatch(r'igl_\w+', v):
                self.via = v
                continue
            m = re.fullmatch(r'(size|outstr)(\d+)', k)
            if m and v:
                getattr(self, m.group(1))[int(m.group(2))] = v
            elif k in ('string', 'trim', 'raw') and v.isdigit():
                getattr(self, {'string': 'strings', 'trim': 'trim',
                               'raw': 'raw'}[k]).add(int(v))
            else:
                raise ValueError('unknown option %r' % o)


def read_calls_table(path):
    table = {}
    with open(path) as f:
        for no, line in enumerate(f, 1):
            line = line.split('#', 1)[0].rstrip()
            if not line.strip():
                continue
            m = re.match(r'\s*(\w+)\s+(\S+)\s*(.*)$', line)
            if not m:
                raise SystemExit('%s:%d: expected "cname fname [options]"'
                                 % (path, no))
            pre, skip, why = m.group(3).partition('skip:')
            opts = pre.split() + (['skip:' + why.strip()] if skip else [])
            try:
                table[m.group(1)] = Entry(m.group(1), m.group(2), opts, no)
            except ValueError as e:
                raise SystemExit('%s:%d: %s' % (path, no, e))
    return table


def read_names_table(path):
    """{C name: FORTRAN name} and {C name: 'device' or 'gl'} (the include
    file a constant goes to when its header section does not say)."""
    names, files = {}, {}
    with open(path) as f:
        for no, line in enumerate(f, 1):
            line = line.split('#', 1)[0].strip()
            if not line:
                continue
            parts = line.split()
            if len(parts) not in (2, 3) or (len(parts) == 3 and
                                            parts[2] not in ('device', 'gl')):
                raise SystemExit('%s:%d: expected "CNAME FNAME [device|gl]"'
                                 % (path, no))
            names[parts[0]] = parts[1].upper()
            if len(parts) == 3:
                files[parts[0]] = parts[2]
    return names, files


# ------------------------------------------------------------- binding --


def size_expr(expr, params):
    """A calls.tab size expression with $N for the C value of argument N."""
    def arg(m):
        i = int(m.group(1))
        if not 1 <= i <= len(params):
            raise Unbindable('size expression names argument %d' % i)
        return '(long)c%d' % i
    return re.sub(r'\$(\d+)', arg, expr)


class Binding:
    """One C call and its FORTRAN entry point."""

    def __init__(self, cname, ret, ptexts, entry):
        self.cname = cname
        self.entry = entry
        self.fname = (entry.fname if entry else cname.lower()[:6]).lower()
        if entry and entry.extra and ptexts and ptexts[-1] == '...':
            ptexts = ptexts[:-1] + [entry.extra]
        self.params = [Param(t, i + 1) for i, t in enumerate(ptexts)]
        if entry:
            for k in (set(entry.size) | set(entry.outstr) | entry.strings |
                      entry.trim | entry.raw):
                if not 1 <= k <= len(self.params):
                    raise Unbindable('calls.tab line %d names argument %d, '
                                     'which it does not have'
                                     % (entry.line, k))
        r = ' '.join(ret.replace('const', '').split())
        if r not in RETURN and r in TYPEDEFS and not TYPEDEFS[r][1]:
            r = TYPEDEFS[r][0]
        if r not in RETURN:
            raise Unbindable('returns %s' % r)
        self.ret = r
        self.fret = RETURN[r]
        self.build()

    # each argument becomes C wrapper parameters, set-up code, the C
    # expression passed, clean-up code and its FORTRAN declaration
    def build(self):
        e = self.entry
        self.cparams, self.hidden, self.pre, self.args = [], [], [], []
        self.post, self.fargs, self.fdecls = [], [], []
        call = '"%s"' % self.fname
        for p in self.params:
            v, i = p.var, p.index
            char_ptr = p.base == 'char' and p.ptr == 1 and not p.dims
            is_string = (char_ptr and (p.const or p.string_type)) or \
                (e and i in e.strings)
            if e and i in e.outstr:
                n = e.outstr[i]
                self.cparams.append('char *%s' % v)
                self.hidden.append('size_t %s_len' % v)
                self.pre.append('char c%d[%s + 1] = {0};' % (i, n))
                self.args.append('c%d' % i)
                self.post.append('igl_fstr_out(%s, %s_len, c%d);' % (v, v, i))
                self.fargs.append(p.describe())
                self.fdecls.append('character*(*) %s' % p.describe())
            elif is_string:
                self.cparams += ['const char *%s' % v,
                                 'const int32_t *%s_n' % v]
                self.hidden.append('size_t %s_len' % v)
                self.pre.append('struct igl_fstr c%d;' % i)
                self.pre.append('igl_fstr_in(&c%d, %s, %s, %s_n, %s_len, %d);'
                                % (i, call, v, v, v,
                                   1 if e and i in e.trim else 0))
                self.args.append('c%d.s' % i)
                self.post.append('igl_fstr_done(&c%d);' % i)
                self.fargs += [p.describe(), 'length']
                self.fdecls += ['character*(*) %s' % p.describe(),
                                'integer*4 length']
            elif char_ptr:
                raise Unbindable('%s is a char * the call may write: give '
                                 'string=%d (a string it reads) or outstr%d=N '
                                 '(a result of up to N characters)'
                                 % (p.describe(), i, i))
            elif p.base == 'char' and (p.ptr or p.dims) and p.fixed_count():
                raise Unbindable('%s is a character array: give it outstr%d=N'
                                 ' or string=%d' % (p.describe(), i, i))
            elif e and i in e.raw:
                self.cparams.append('void *%s' % v)
                self.args.append(v)
                self.fargs.append(p.describe())
                self.fdecls.append('integer*2 %s(*)' % p.describe())
            elif p.is_array:
                self.array(p, call)
            else:
                self.scalar(p, call)
        self.fsig = '%s(%s)' % (self.fname, ', '.join(self.fargs))

    def scalar(self, p, call):
        if p.base not in SCALAR:
            raise Unbindable('%s has type %s' % (p.describe(), p.base))
        kind, ctype = SCALAR[p.base]
        v, i = p.var, p.index
        if kind == 'ch':
            self.cparams.append('const char *%s' % v)
            self.hidden.append('size_t %s_len' % v)
            self.pre.append('char c%d;' % i)
            self.pre.append('if (igl_fchar(%s, %s, %s_len, &c%d) < 0) { FAIL; }'
                            % (call, v, v, i))
        elif kind in ('r4', 'r8'):
            self.cparams.append('const %s *%s' % (
                'float' if kind == 'r4' else 'double', v))
            self.pre.append('%s c%d = *%s;' % (ctype, i, v))
        elif kind == 'i2':
            self.cparams.append('const int16_t *%s' % v)
            self.pre.append('short c%d = *%s;' % (i, v))
        else:
            self.cparams.append('const int32_t *%s' % v)
            conv = {'i4': '(%s)*%s' % (ctype, v),
                    'u4': '(%s)(uint32_t)*%s' % (ctype, v),
                    'lg': '*%s != 0' % v,
                    's4': 'igl_fshort(%s, *%s)' % (call, v),
                    'us4': 'igl_fushort(%s, *%s)' % (call, v),
                    'uc4': 'igl_fuchar(%s, *%s)' % (call, v)}[kind]
            self.pre.append('%s c%d = %s;' % (ctype, i, conv))
        self.args.append('c%d' % i)
        self.fargs.append(p.describe())
        self.fdecls.append('%s %s' % (FTYPE[kind], p.describe()))

    def array(self, p, call):
        v, i, e = p.var, p.index, self.entry
        if p.base not in ELEMENT:
            raise Unbindable('%s points to %s' % (p.describe(), p.base))
        ftype = ELEMENT[p.base]
        dims = p.fortran_dims()
        scalar_ptr = p.ptr == 1 and not p.dims
        if ftype is not None:
            self.cparams.append('%svoid *%s' % ('const ' if p.const else '',
                                                v))
            self.args.append('(void *)%s' % v)
            self.fargs.append(p.describe())
            self.fdecls.append('%s %s%s' % (ftype, p.describe(),
                                            '' if scalar_ptr else dims))
            return
        # C long elements: an INTEGER*4 copy of known size
        n = p.fixed_count()
        if e and i in e.size:
            count = size_expr(e.size[i], self.params)
        elif n:
            count = str(n)
        else:
            raise Unbindable(
                '%s is an array or pointer of C %s of unknown length: give '
                'its element count as size%d=EXPR (EXPR in C, $N for '
                'argument N; size%d=1 for one value)'
                % (p.describe(), p.base, i, i))
        uns = 1 if p.base in UNSIGNED_LONGS else 0
        self.cparams.append('%sint32_t *%s' % ('const ' if p.const else '', v))
        self.pre.append('long n%d = %s;' % (i, count))
        self.pre.append('long *c%d = igl_flongs_in(%s, %s, n%d, %d);'
                        % (i, call, v, i, uns))
        self.pre.append('if (!c%d) { FAIL; }' % i)
        self.args.append('(void *)c%d' % i)
        if p.const:
            self.post.append('igl_flongs_free(c%d);' % i)
        else:
            self.post.append('igl_flongs_out(%s, c%d, n%d);' % (v, i, i))
        self.fargs.append(p.describe())
        self.fdecls.append('%s %s%s' % (
            'logical' if p.base == 'Boolean' else 'integer*4', p.describe(),
            '' if (n == 1 or count == '1') and scalar_ptr else dims))

    def c_source(self):
        rtype = {None: 'void', 'integer*4': 'int32_t', 'logical': 'int32_t',
                 'real': 'float', 'real*8': 'double'}[self.fret]
        params = self.cparams + self.hidden
        lines = ['/* %s%s %s */' % (
            (self.fret + ' function ') if self.fret else 'subroutine ',
            self.fsig, '<- ' + self.cname)]
        lines.append('IGL_FORTRAN_API %s %s_(%s)' % (
            rtype, self.fname, ', '.join(params) or 'void'))
        lines.append('{')
        fail = 'return;' if rtype == 'void' else 'return 0;'
        # allocations that fail release what came before them
        done, pending = [], []
        for s in self.pre:
            if 'FAIL' in s:
                s = s.replace('FAIL;', ' '.join(done + [fail]))
            lines.append('    ' + s)
            done += pending
            pending = []
            m = re.match(r'long \*c(\d+) = ', s)
            if m:
                pending.append('igl_flongs_free(c%s);' % m.group(1))
            m = re.match(r'igl_fstr_in\(&c(\d+)', s)
            if m:
                done.append('igl_fstr_done(&c%s);' % m.group(1))
        via = self.entry.via if self.entry else None
        callexpr = '%s(%s)' % (via or self.cname, ', '.join(self.args))
        if rtype == 'void':
            lines.append('    %s;' % callexpr)
        elif self.fret == 'logical':
            lines.append('    %s r = %s != 0;' % (rtype, callexpr))
        elif rtype == 'int32_t':
            lines.append('    %s r = (%s)%s;' % (rtype, rtype, callexpr))
        else:
            lines.append('    %s r = %s;' % (rtype, callexpr))
        for s in self.post:
            lines.append('    ' + s)
        if rtype != 'void':
            lines.append('    return r;')
        lines.append('}')
        return '\n'.join(lines) + '\n'

    def interface(self):
        head = ('%s function ' % self.fret) if self.fret else 'subroutine '
        groups = []
        for d in self.fdecls:
            t, _, n = d.rpartition(' ')
            if groups and groups[-1][0] == t:
                groups[-1][1].append(n)
            else:
                groups.append((t, [n]))
        decl = '; '.join('%s %s' % (t, ', '.join(n)) for t, n in groups)
        return head + self.fsig + ('; ' + decl if decl else '')


def bind_all(decls, table):
    """Bindings, [(cname, reason)] for what has no binding, problems."""
    bindings, unbound, problems = [], [], []
    for cname, ret, params, line in decls:
        e = table.get(cname)
        if e and e.skip:
            unbound.append((cname, e.skip))
            continue
        if cname.startswith('irisgl_') and not e:
            unbound.append((cname, 'library extension without a FORTRAN '
                            'form'))
            continue
        try:
            bindings.append(Binding(cname, ret, params, e))
        except Unbindable as why:
            unbound.append((cname, 'NOT BOUND: %s' % why))
            problems.append(
                'include/irisgl.h:%d: %s: %s; add a line for %s to '
                'tools/fortran/calls.tab (or "%s - skip: why" when it has '
                'no FORTRAN form)' % (line, cname, why, cname, cname))
    seen = {}
    for b in bindings:
        if b.fname in seen:
            problems.append(
                'tools/fortran/calls.tab: %s and %s both get the FORTRAN '
                'name %s; give one of them its manual page name'
                % (seen[b.fname], b.cname, b.fname))
        seen[b.fname] = b.cname
    return bindings, unbound, problems


# ----------------------------------------------------------- constants --

SKIP_DEFINES = {'NULL', 'TRUE', 'FALSE'}


def is_device_section(title):
    """The header's device section ("Devices (SGI device.h)") and any
    section of its own that says it holds device.h's names."""
    return bool(re.search(r'\bdevice\.h\b', title)) or \
        title.lower().startswith('devices')


def fortran_constants(text, names_table, fnames, files=None):
    """[(FNAME, value, is_device, cname)] and problems, in header order."""
    known, items, problems = {}, [], []
    for cname, value, section, line in constants(text):
        if cname.startswith('IRISGL') or cname.startswith('IGL_') or \
                cname in SKIP_DEFINES or cname in known:
            continue
        v = evaluate(value, known)
        if v is None or isinstance(v, bool):
            continue
        if isinstance(v, int):
            if not -2**31 <= v < 2**32:
                continue
            if v >= 2**31:
                v -= 2**32      # the INTEGER*4 with the same 32 bits
        known[cname] = v
        dev = is_device_section(section)
        if files and cname in files:
            dev = files[cname] == 'device'
        items.append((cname, v, dev, line))
    taken = {f.upper(): 'the call ' + c for f, c in fnames.items()}
    out = []
    for cname, v, dev, line in items:        # SGI's names first
        if cname in names_table:
            f = names_table[cname]
            if f in taken:
                problems.append('tools/fortran/names.tab: %s gets %s, taken '
                                'by %s' % (cname, f, taken[f]))
            taken[f] = cname
    # a cut name two constants would share goes to neither
    plain = {}
    for cname, v, dev, line in items:
        if cname not in names_table:
            p = cname.replace('_', '').upper()[:6]
            plain.setdefault(p, []).append(cname)
    for cname, v, dev, line in items:
        f = names_table.get(cname)
        if not f:
            p = cname.replace('_', '').upper()[:6]
            f = six_char_name(cname, taken, len(plain[p]) > 1)
            taken[f] = cname
        out.append((f, v, dev, cname))
    return out, problems


def six_char_name(cname, taken, shared):
    plain = cname.replace('_', '').upper()[:6]
    if plain not in taken and not shared:
        return plain
    # SGI's way for long token families: the first word, the initials of
    # the middle words, then the last word (GD_BITS_NORM_SNG_RED: GDBNSR)
    words = [w for w in cname.upper().split('_') if w]
    if len(words) > 2 or (len(words) == 2 and len(words[0]) < 6):
        cand = (words[0] + ''.join(w[0] for w in words[1:-1]) +
                words[-1])[:6]
        if cand not in taken:
            return cand
    if plain not in taken:
        return plain
    for k in range(1, 1000):
        cand = plain[:6 - len(str(k))] + str(k)
        if cand not in taken:
            return cand
    raise SystemExit('no FORTRAN name for %s' % cname)


# ------------------------------------------------------------- writers --
def write_atomic(path, text):
    """Writes path whole or not at all; '-' is standard output."""
    if path == '-':
        sys.stdout.write(text)
        return
    tmp = path + '.tmp'
    with open(tmp, 'w') as f:
        f.write(text)
    os.replace(tmp, path)


C_HEAD = '''/*
 * The IRIS GL FORTRAN entry points, generated by tools/fortran/genbind.py
 * from include/irisgl.h and tools/fortran/calls.tab: do not edit.
 * Conventions: docs/fortran.md; conversions: lib/dispatch/fortran.c.
 */
#include <stdint.h>

/* the wrappers convert to the C types themselves and call the real
 * entry points, not the header's sized macros */
#define IRISGL_NO_SIZED_OUT
#include "irisgl.h"
#include "fortran.h"

'''


def c_file(bindings, unbound):
    parts = [C_HEAD]
    for b in bindings:
        parts.append(b.c_source() + '\n')
    parts.append('/* Without a FORTRAN entry point:\n')
    for cname, why in unbound:
        parts.append(' *   %s: %s\n' % (cname, why.replace('*/', '* /')))
    parts.append(' */\n')
    return ''.join(parts)


F_HEAD = '''!
!     {name} - IRIS GL {what} for FORTRAN (libirisgl).
!     Generated by tools/fortran/genbind.py from include/irisgl.h: do
!     not edit.  Names are SGI's six-character forms; fixed or free form.
!
'''


def fortran_include(name, what, consts, bindings):
    out = [F_HEAD.format(name=name, what=what)]
    for f, v, dev, cname in consts:
        t = 'real*4' if isinstance(v, float) else 'integer*4'
        val = repr(float(v)) if isinstance(v, float) else str(v)
        out.append('       %-9s %s\n' % (t, f))
        out.append('       parameter (%s = %s)\n' % (f, val))
    if bindings:
        out.append('!\n!     the FORTRAN functions\n!\n')
        for b in bindings:
            if b.fret:
                out.append('       %-9s %s\n' % (b.fret, b.fname))
    return ''.join(out)


ROW = re.compile(r'^\|\s*(\w+)\s*\|([^|]*)\|([^|]*)\|(.*)$')


def coverage(path, by_call, fix):
    """Fills (fix) or checks the fortran column; returns the problems."""
    with open(path) as f:
        lines = f.read().split('\n')
    problems = []
    for no, line in enumerate(lines):
        m = ROW.match(line)
        if not m or m.group(1) == 'call':
            continue
        want = by_call.get(m.group(1), '-')
        if m.group(3).strip() != want:
            problems.append('%s:%d: %s: fortran column says %r, the binding '
                            '%r (make fortran-coverage fills it)'
                            % (path, no + 1, m.group(1), m.group(3).strip(),
                               want))
            lines[no] = '| %s |%s| %s |%s' % (m.group(1), m.group(2), want,
                                              m.group(4))
    if fix and problems:
        write_atomic(path, '\n'.join(lines))
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('header')
    ap.add_argument('--calls', default=os.path.join(HERE, 'calls.tab'))
    ap.add_argument('--names', default=os.path.join(HERE, 'names.tab'))
    ap.add_argument('--c')
    ap.add_argument('--fgl')
    ap.add_argument('--fdevice')
    ap.add_argument('--list')
    ap.add_argument('--coverage')
    ap.add_argument('--check-coverage')
    ap.add_argument('--check', action='store_true')
    a = ap.parse_args()
    text = read_header(a.header)
    learn_typedefs(text)
    bindings, unbound, problems = bind_all(declarations(text),
                                           read_calls_table(a.calls))
    fnames = {b.fname: b.cname for b in bindings}
    names, files = read_names_table(a.names)
    consts, cproblems = fortran_constants(text, names, fnames, files)
    problems += cproblems
    if a.c:
        write_atomic(a.c, c_file(bindings, unbound))
    if a.fgl:
        write_atomic(a.fgl, fortran_include(
            'fgl.h', 'constants and function types',
            [c for c in consts if not c[2]], bindings))
    if a.fdevice:
        write_atomic(a.fdevice, fortran_include(
            'fdevice.h', 'device constants', [c for c in consts if c[2]],
            []))
    if a.list:
        rows = ['%s\t%s\t%s\n' % (b.cname, b.fname, b.interface())
                for b in bindings]
        rows += ['%s\t-\t%s\n' % (c, why) for c, why in unbound]
        rows += ['#const\t%s\t%s\n' % (c[3], c[0]) for c in consts]
        write_atomic(a.list, ''.join(sorted(rows)))
    by_call = {b.cname: b.fname for b in bindings}
    if a.coverage:
        coverage(a.coverage, by_call, True)
    if a.check_coverage:
        bad = coverage(a.check_coverage, by_call, False)
        for p in bad:
            print(p)
        if bad:
            return 1
    if a.check:
        for p in problems:
            print(p)
        return 1 if problems else 0
    return 0


if __name__ == '__main__':
    sys.exit(main())
