#!/usr/bin/env python3
"""Checks that every test of tests/**/CMakeLists.txt carries ctest labels, all of them known.

A GoogleTest executable (duloc_add_test) states them with LABELS; a test of add_test gets them from
set_tests_properties(... PROPERTIES LABELS ...). The labels are those of tests/README.md; `unit`
excludes `dds`, `process` and `netns`; `netns` goes with `process`. gtest_discover_tests is called
by duloc_add_test only. Prints each test without labels, each unknown label and each such call, and
exits 1.
"""
import argparse
import pathlib
import sys

KNOWN = {'unit', 'dds', 'process', 'netns', 'e2e', 'fuzz', 'lint'}
DULOC_ADD_TEST_KEYWORDS = {'SOURCES', 'LIBS', 'LABELS'}
GTEST_COMMANDS = ('gtest_discover_tests', 'gtest_add_tests')


def commands(text):
    """Yields (name, arguments, line) of each command call, comments skipped (CMake's syntax,
    enough of it for these files: quoted and unquoted arguments, nested parentheses; no bracket
    arguments or bracket comments)."""
    i, line, n = 0, 1, len(text)
    while i < n:
        c = text[i]
        if c == '\n':
            line += 1
            i += 1
        elif c == '#':
            i = text.find('\n', i)
            i = n if i < 0 else i
        elif c.isalpha() or c == '_':
            start = i
            while i < n and (text[i].isalnum() or text[i] == '_'):
                i += 1
            name = text[start:i].lower()
            while i < n and text[i] in ' \t':
                i += 1
            if i >= n or text[i] != '(':
                continue
            at = line
            args, i, line = arguments(text, i + 1, line)
            yield name, args, at
        else:
            i += 1


def arguments(text, i, line):
    args, depth, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == '\n':
            line += 1
            i += 1
        elif c in ' \t\r':
            i += 1
        elif c == '#':
            i = text.find('\n', i)
            i = n if i < 0 else i
        elif c == '(':
            depth += 1
            i += 1
        elif c == ')':
            if depth == 0:
                return args, i + 1, line
            depth -= 1
            i += 1
        elif c == '"':
            j = i + 1
            while text[j] != '"':
                j += 2 if text[j] == '\\' else 1
            args.append(text[i + 1:j])
            line += text.count('\n', i, j)
            i = j + 1
        else:
            j = i
            while j < n and text[j] not in ' \t\r\n()#"':
                j += 2 if text[j] == '\\' else 1
            args.append(text[i:j])
            i = j
    raise ValueError(f'unbalanced parentheses after line {line}')


def split_labels(values):
    return [label for value in values for label in value.split(';') if label]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('root', nargs='?', default=pathlib.Path(__file__).resolve().parents[1],
                        type=pathlib.Path, help='the project folder (default: this checkout)')
    root = parser.parse_args().root.resolve()
    problems = []
    tests = {}  # ctest name or GoogleTest executable -> (where, labels)
    files = sorted((root / 'tests').rglob('CMakeLists.txt'))
    for path in files:
        function = None
        for name, args, line in commands(path.read_text()):
            where = f'{path.relative_to(root)}:{line}'
            if name == 'function':
                function = args[0] if args else ''
            elif name == 'endfunction':
                function = None
            elif name in GTEST_COMMANDS and function != 'duloc_add_test':
                problems.append(f'{where}: {name} outside duloc_add_test (no labels)')
            elif name == 'duloc_add_test' and function is None:
                labels, keyword = [], None
                for arg in args[1:]:
                    if arg in DULOC_ADD_TEST_KEYWORDS:
                        keyword = arg
                    elif keyword == 'LABELS':
                        labels.append(arg)
                tests[args[0]] = (where, split_labels(labels))
            elif name == 'add_test' and function is None:
                test = args[args.index('NAME') + 1] if 'NAME' in args else args[0]
                tests.setdefault(test, (where, []))
            elif name == 'set_tests_properties' and 'PROPERTIES' in args:
                split = args.index('PROPERTIES')
                pairs = args[split + 1:]
                labels = [pairs[k + 1] for k in range(0, len(pairs) - 1, 2) if pairs[k] == 'LABELS']
                for test in args[:split]:
                    if test in tests:
                        tests[test][1].extend(split_labels(labels))
    for test, (where, labels) in sorted(tests.items(), key=lambda item: item[1][0]):
        if not labels:
            problems.append(f'{where}: {test} has no labels')
        for label in sorted(set(labels) - KNOWN):
            problems.append(f'{where}: {test}: unknown label "{label}" (known: '
                            f'{", ".join(sorted(KNOWN))})')
        if 'unit' in labels and {'dds', 'process', 'netns'} & set(labels):
            problems.append(f'{where}: {test}: unit with dds, process or netns')
        if 'netns' in labels and 'process' not in labels:
            problems.append(f'{where}: {test}: netns without process')
    for problem in problems:
        print(problem)
    print(f'check_test_labels: {len(files)} files, {len(tests)} tests and GoogleTest executables, '
          f'{len(problems)} problems')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
