#!/usr/bin/env python3
"""Checks that every #include "duloc/..." of the project's sources stays within cmake/layers.txt.

A header's layer is the folder whose include/ directory holds it (a top-level folder, or
tools/<program>); the generated wire types (<duloc/wire/gen/...>) belong to wire. tests/ may
include everything. Prints each include that crosses a layer the table does not allow and exits 1.
"""
import argparse
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](duloc/[A-Za-z0-9_]+)/')
SOURCES = ('.cpp', '.hpp', '.h', '.cc')


def layer_of(root, path):
    parts = path.relative_to(root).parts
    if parts[0] == 'tools' and len(parts) > 2:
        return 'tools/' + parts[1]
    return parts[0]


def read_table(root):
    table = {}
    for line in (root / 'cmake' / 'layers.txt').read_text().splitlines():
        match = re.match(r'^([a-z_/]+):(.*)$', line)
        if match:
            table[match.group(1)] = {match.group(1), *match.group(2).split()}
    return table


def prefix_layers(root):
    """'duloc/core' -> {'core'}: where each include prefix's headers live."""
    owners = {'duloc/wire': {'wire'}}
    for include_dir in root.glob('**/include/duloc/*'):
        if include_dir.is_dir() and 'build' not in include_dir.relative_to(root).parts[0]:
            prefix = 'duloc/' + include_dir.name
            owners.setdefault(prefix, set()).add(layer_of(root, include_dir))
    return owners


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('root', nargs='?', default=pathlib.Path(__file__).resolve().parents[1],
                        type=pathlib.Path, help='the project folder (default: this checkout)')
    root = parser.parse_args().root.resolve()
    table = read_table(root)
    owners = prefix_layers(root)
    problems = []
    checked = 0
    for layer in table:
        for source in sorted((root / layer).rglob('*')):
            if source.suffix not in SOURCES or not source.is_file():
                continue
            checked += 1
            for number, line in enumerate(source.read_text(errors='replace').splitlines(), 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                homes = owners.get(match.group(1))
                if homes is None:
                    problems.append(f'{source.relative_to(root)}:{number}: {match.group(1)} is no '
                                    'folder\'s include/ prefix')
                elif not homes & table[layer]:
                    problems.append(f'{source.relative_to(root)}:{number}: {layer} includes '
                                    f'{match.group(1)} ({", ".join(sorted(homes))}), '
                                    'which cmake/layers.txt does not allow')
    for problem in problems:
        print(problem)
    print(f'check_layers: {checked} files, {len(problems)} includes across the layers')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
