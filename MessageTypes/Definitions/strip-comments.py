#!/usr/bin/env python3
"""Remove comment prose from ROS interface definitions, keeping what the ROS parsers read.

Usage:
  strip-comments.py SRC DST   strip every .msg/.srv/.action under SRC into DST (same relative
                              paths), then check each output against its input; the dialect of
                              a file is the first path part below SRC that is 'ros1' or 'ros2'
  strip-comments.py --check SRC DST   only the check, for trees already stripped
  strip-comments.py --self-test       the edge cases below, against both dialects

What each dialect's parser reads, and so what must survive:

ROS 1 (genmsg msg_loader.py, noetic): a line whose text before the first '#' is blank is
ignored. A line is a constant when '=' occurs before the first '#'. A *string* constant's value is
everything after the first '=' of the whole line, stripped: '#' and what follows it are part of
the value ("strings contain anything to the right of the equals sign, there are no comments
allowed"). Every other line ends at its first '#'. Sections of .srv/.action are split at lines
that start with '---'. ROS 1 has no default values.

ROS 2 (rosidl_adapter parser.py, humble and rolling alike): tabs read as spaces; a line ends at
its first '#', inside quotes or not, so a '#' can never be part of a ROS 2 string constant or
default value. What remains after the field name is the default value; after '=' the constant's
value. Sections are split at lines equal to '---'.

So stripping cuts each line at its first '#', except ROS 1 string constants, which stay whole;
trailing blanks go, separators become exactly '---', runs of blank lines become one and blank
lines at the start or end of a section go.
"""

import os
import sys

COMMENT = '#'
SEPARATOR = '---'
EXTENSIONS = ('.msg', '.srv', '.action')


def _is_separator(line, dialect):
    if dialect == 'ros1':
        return line.startswith(SEPARATOR)
    return line == SEPARATOR


def _is_ros1_string_constant(line):
    code = line.split(COMMENT)[0]
    if '=' not in code:
        return False
    words = code.split()
    return bool(words) and words[0] == 'string'


def strip_text(text, dialect):
    """Return text without comment prose, for the given dialect ('ros1' or 'ros2')."""
    out = []
    for raw in text.splitlines():
        if _is_separator(raw, dialect):
            while out and out[-1] == '':
                out.pop()
            out.append(SEPARATOR)
            continue
        if dialect == 'ros1' and _is_ros1_string_constant(raw):
            line = raw.rstrip()
        else:
            line = raw.split(COMMENT)[0].rstrip()
        if not line.strip():
            # Blank: keep one, never right after a separator or at the start.
            if out and out[-1] not in ('', SEPARATOR):
                out.append('')
            continue
        out.append(line)
    while out and out[-1] == '':
        out.pop()
    return '\n'.join(out) + '\n' if out else ''


# --- The check: an extraction written after each parser's rules, independent of strip_text. ---

def _sections(text, dialect):
    sections = [[]]
    for line in text.splitlines():
        if _is_separator(line, dialect):
            sections.append([])
        else:
            sections[-1].append(line)
    return sections


def _extract_ros1(lines):
    items = []
    for orig in lines:
        clean = orig.split(COMMENT)[0].strip()
        if not clean:
            continue
        words = [w for w in (x.strip() for x in clean.split(' ')) if w]
        if '=' in clean:
            if words[0] == 'string':
                idx = orig.find('=')
                name = orig[orig.find(' ') + 1:idx].strip()
                items.append(('const', 'string', name, orig[idx + 1:].strip()))
            else:
                name, value = [x.strip() for x in ' '.join(words[1:]).split('=')]
                items.append(('const', words[0], name, value))
        else:
            if len(words) != 2:
                raise ValueError('not a ROS 1 field: %r' % orig)
            items.append(('field', words[0], words[1]))
    return items


def _extract_ros2(lines):
    items = []
    for line in lines:
        line = line.replace('\t', ' ').rstrip()
        idx = line.find(COMMENT)
        if idx >= 0:
            line = line[:idx].rstrip()
        if not line.strip():
            continue
        type_string, _, rest = line.partition(' ')
        rest = rest.lstrip()
        if not rest:
            raise ValueError('not a ROS 2 field: %r' % line)
        if '=' in rest:
            name, _, value = rest.partition('=')
            items.append(('const', type_string, name.rstrip(), value.lstrip()))
        else:
            name, _, default = rest.partition(' ')
            items.append(('field', type_string, name, default.lstrip() or None))
    return items


def extract(text, dialect):
    """The sections of a definition as lists of fields and constants, as the parser reads them."""
    ex = _extract_ros1 if dialect == 'ros1' else _extract_ros2
    return [ex(section) for section in _sections(text, dialect)]


def check_pair(before, after, dialect):
    """Return a problem description, or None when both texts read the same."""
    a, b = extract(before, dialect), extract(after, dialect)
    if a != b:
        return 'read differently:\n  before %r\n  after  %r' % (a, b)
    if COMMENT in after:
        leftover = [ln for ln in after.splitlines() if COMMENT in ln
                    and not (dialect == 'ros1' and _is_ros1_string_constant(ln))]
        if leftover:
            return 'comment left: %r' % leftover
    if strip_text(after, dialect) != after:
        return 'stripping the output again changes it'
    return None


def _dialect_of(rel):
    for part in rel.split(os.sep):
        if part in ('ros1', 'ros2'):
            return part
    raise ValueError('no ros1/ros2 folder in path: ' + rel)


def _definition_files(root):
    for dirpath, _, files in os.walk(root):
        for f in sorted(files):
            if f.endswith(EXTENSIONS):
                yield os.path.relpath(os.path.join(dirpath, f), root)


def run(src, dst, write):
    problems, count, kept_hash = 0, 0, []
    for rel in sorted(_definition_files(src)):
        dialect = _dialect_of(rel)
        with open(os.path.join(src, rel), encoding='utf-8') as h:
            before = h.read()
        target = os.path.join(dst, rel)
        if write:
            os.makedirs(os.path.dirname(target), exist_ok=True)
            with open(target, 'w', encoding='utf-8', newline='\n') as h:
                h.write(strip_text(before, dialect))
        with open(target, encoding='utf-8') as h:
            after = h.read()
        problem = check_pair(before, after, dialect)
        if problem:
            problems += 1
            print('%s: %s' % (rel, problem), file=sys.stderr)
        count += 1
        kept_hash += ['%s: %s' % (rel, ln) for ln in after.splitlines() if COMMENT in ln]
    for line in kept_hash:
        print('kept # (ROS 1 string constant): ' + line)
    print('%d files checked, %d read differently' % (count, problems))
    return 1 if problems else 0


SELF_TESTS = [
    # (dialect, input, expected output)
    ('ros1', '# prose\n\n\nint32 a  # trailing\n\n\n\nint32 b\n', 'int32 a\n\nint32 b\n'),
    ('ros1', 'string FOO="a#b"\n', 'string FOO="a#b"\n'),
    ('ros1', 'string C=has # in it\n', 'string C=has # in it\n'),
    ('ros1', 'int32 X=5 # five\nstring s # no constant = here\n', 'int32 X=5\nstring s\n'),
    ('ros1', 'int32 a\n\n--- # response\n\nint32 b\n', 'int32 a\n---\nint32 b\n'),
    ('ros2', 'string FOO="a#b"\n', 'string FOO="a\n'),
    ('ros2', 'string s "x # y"\nint32 i 5 # five\n', 'string s "x\nint32 i 5\n'),
    ('ros2', 'int32 a\n#c\n---\n\n# c\n---\nint32 f\n', 'int32 a\n---\n---\nint32 f\n'),
    ('ros2', 'int8 A = -1\t# tab\n', 'int8 A = -1\n'),
]


def self_test():
    failed = 0
    for dialect, text, expected in SELF_TESTS:
        got = strip_text(text, dialect)
        problem = check_pair(text, got, dialect)
        if got != expected or problem:
            failed += 1
            print('FAIL %s %r -> %r (expected %r) %s' % (dialect, text, got, expected, problem or ''))
    print('%d passed, %d failed' % (len(SELF_TESTS) - failed, failed))
    return 1 if failed else 0


if __name__ == '__main__':
    args = sys.argv[1:]
    if args == ['--self-test']:
        sys.exit(self_test())
    if len(args) == 3 and args[0] == '--check':
        sys.exit(run(args[1], args[2], write=False))
    if len(args) == 2:
        sys.exit(run(args[0], args[1], write=True))
    print(__doc__, file=sys.stderr)
    sys.exit(2)
