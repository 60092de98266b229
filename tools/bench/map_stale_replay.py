#!/usr/bin/python3
"""Replays the monitor's MAP_STALE rule (server/monitor/src/map_stale_rule.cpp) offline on the
per-sweep change evidence of `duloc-agent replay --evidence-out` and scores it against the simulator's
record of the day's changes (world.json `changes`, on 50 m tiles as tools/replay/src/changed_tiles.cpp).

Reports are what the agent sends: per vehicle one per second of sensor time, per tile the evidence
sub-cells (--cell, a multiple of the CSV's cell). Only raising is replayed (a flagged tile is one
that was ever raised; clearing needs 300 s without stale evidence). Judged tiles: at least
--judged-points matched points from each of --judged-vehicles vehicles over the day (the fleet
report's definition).

  tools/bench/map_stale_replay.py --world DIR/sim/world.json --sim DIR/sim \\
      --evidence IGV01=ev/IGV01.csv IGV02=ev/IGV02.csv ... [--json out.json] [--explain]
"""
import argparse
import collections
import csv
import json
import math
import sys

import numpy as np

TILE_M = 50.0


def footprint(x, y, length, width, yaw):
    c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
    hx, hy = 0.5 * (length * c + width * s), 0.5 * (length * s + width * c)
    return x - hx, y - hy, x + hx, y + hy


def cells_of(fp, size):
    return {(ix, iy) for ix in range(math.floor(fp[0] / size), math.floor(fp[2] / size) + 1)
            for iy in range(math.floor(fp[1] / size), math.floor(fp[3] / size) + 1)}


def changes(world):
    """(what, footprint) of every changed thing: container slots and moved cranes."""
    out, slots = [], world['slots']
    for change in world['changes']['slots']:
        slot = slots[change['slot']]
        length = 6.06 if slot['container'] == '20ft' else 12.19
        out.append(('slot ' + change['change'], footprint(*slot['centre_m'][:2], length, 2.44, slot['yaw_rad'])))
    # Ships that sailed or arrived (worlds with a port's ageing): their hull footprint.
    for ship in world['changes'].get('ships', []):
        (x0, y0), (x1, y1) = ship['min_m'], ship['max_m']
        out.append(('ship ' + ship['change'], (x0, y0, x1, y1)))
    objects = {o['id']: o for o in world['objects']}
    slot_objects = {c['object_id'] for c in world['changes']['slots']}
    slot_objects |= {s['object_id'] for s in world['changes'].get('ships', [])}
    for oid in world['changes']['changed_ids']:
        if oid not in objects or oid in slot_objects:
            continue
        for shape in objects[oid].get('shapes', []):
            c, size = shape['centre_m'], shape['size_m']
            out.append((objects[oid]['kind'], footprint(c[0], c[1], size[0], size[1], shape.get('yaw_rad', 0.0))))
    return out


def changed_tiles(world):
    counts = collections.Counter()
    for _, fp in changes(world):
        for t in cells_of(fp, TILE_M):
            counts[t] += 1
    return counts


def observed_tiles(sim_dir, vehicles):
    """As the fleet report: tiles within 60 m of the vehicle's true path, once a second."""
    observed = set()
    for v in vehicles:
        gt = np.loadtxt(f'{sim_dir}/{v}/ground_truth.tum')[::50]
        for x, y in gt[:, 1:3]:
            for dx in np.arange(-60.0, 60.1, 25.0):
                for dy in np.arange(-60.0, 60.1, 25.0):
                    observed.add((math.floor((x + dx) / TILE_M), math.floor((y + dy) / TILE_M)))
    return observed


def load_reports(evidence, cell_m, count_column):
    """Per (second, vehicle): {tile: {sub-cell: [points, unexplained]}}, in time order."""
    reports = collections.defaultdict(lambda: collections.defaultdict(lambda: collections.defaultdict(lambda: [0, 0])))
    t0 = None
    for vehicle, path in evidence:
        with open(path, newline='') as f:
            rows = csv.DictReader(f)
            data = [(int(r['stamp_ns']), float(r['cell_m']), int(r['ix']), int(r['iy']), int(r['points']),
                     int(r[count_column])) for r in rows]
        if not data:
            continue
        src = data[0][1]
        factor = cell_m / src
        if abs(factor - round(factor)) > 1e-9 or round(TILE_M / cell_m) * cell_m != TILE_M:
            sys.exit(f'--cell {cell_m} must be a multiple of the CSV cell {src} m and divide {TILE_M} m')
        factor = int(round(factor))
        t0 = min(t0, data[0][0]) if t0 is not None else data[0][0]
        for stamp, _, ix, iy, points, unexplained in data:
            sx, sy = ix // factor, iy // factor
            per_tile = int(round(TILE_M / cell_m))
            tile = (sx // per_tile, sy // per_tile)
            acc = reports[(stamp, vehicle)][tile][(sx % per_tile, sy % per_tile)]
            acc[0] += points
            acc[1] += unexplained
    by_second = collections.defaultdict(lambda: collections.defaultdict(lambda: collections.defaultdict(lambda: [0, 0])))
    for (stamp, vehicle), tiles in reports.items():
        second = (stamp - t0) // 1_000_000_000
        for tile, cells in tiles.items():
            for cell, (p, u) in cells.items():
                acc = by_second[(second, vehicle)][tile][cell]
                acc[0] += p
                acc[1] += u
    return sorted(by_second.items())


class TileRule:
    """The raising half of duloc::monitor::TileStaleRule."""

    def __init__(self, p):
        self.p, self.cells, self.active = p, collections.defaultdict(collections.deque), False
        self.raised_by = None

    def enough(self, reports):
        stale = collections.defaultdict(list)
        for vehicle, t, share, is_stale in reports:
            if is_stale:
                stale[vehicle].append(t)
        n_stale = sum(len(v) for v in stale.values())
        if n_stale < self.p.min_stale_ratio * len(reports):
            return False
        if len(stale) >= self.p.min_vehicles:
            return True
        return any(len(ts) >= self.p.one_vehicle_reports and ts[-1] - ts[0] >= self.p.one_vehicle_span_s
                   for ts in stale.values())

    def on_report(self, vehicle, t, cells):
        for key in list(self.cells):
            q = self.cells[key]
            while q and t - q[0][1] > self.p.window_s:
                q.popleft()
            if not q:
                del self.cells[key]
        for cell, (points, unexplained) in sorted(cells.items()):
            if points < self.p.cell_min_points or unexplained > points:
                continue
            share = unexplained / points
            is_stale = unexplained >= self.p.cell_min_unexplained and share >= self.p.share_raise
            q = self.cells[cell]
            q.append((vehicle, t, share, is_stale))
            if is_stale and not self.active and self.enough(q):
                self.active, self.raised_by = True, (cell, t, sorted({r[0] for r in q if r[3]}))


def replay(reports, params):
    rules = {}
    totals = collections.defaultdict(collections.Counter)  # tile -> vehicle -> points
    for (second, vehicle), tiles in reports:
        for tile, cells in tiles.items():
            totals[tile][vehicle] += sum(c[0] for c in cells.values())
            rules.setdefault(tile, TileRule(params)).on_report(vehicle, float(second), cells)
    return rules, totals


def score(flagged, changed, observed, judged):
    share = lambda a, b: a / b if b else None
    changed_observed = [t for t in observed if t in changed]
    changed_judged = [t for t in changed_observed if t in judged]
    return {
        'observed_tiles': len(observed), 'changed_observed_tiles': len(changed_observed),
        'judged_tiles': len(judged & observed), 'changed_judged_tiles': len(changed_judged),
        'flagged_tiles': len(flagged),
        'precision': share(sum(t in changed for t in flagged), len(flagged)),
        'recall': share(sum(t in flagged for t in changed_observed), len(changed_observed)),
        'recall_judged': share(sum(t in flagged for t in changed_judged), len(changed_judged)),
    }


def explain(world, rules, flagged, changed, judged, observed, params):
    """What the false alarms sat on, and what the judged misses looked like."""
    sub = params.cell
    things = collections.defaultdict(collections.Counter)
    for o in world['objects']:
        for shape in o.get('shapes', []):
            c, size = shape['centre_m'], shape['size_m']
            for cell in cells_of(footprint(c[0], c[1], size[0], size[1], shape.get('yaw_rad', 0.0)), sub):
                things[cell][o['kind']] += 1
    per_tile = int(round(TILE_M / sub))
    print('false alarms (tile, raising sub-cell, vehicles, static things in the sub-cell):')
    for tile in sorted(t for t in flagged if t not in changed):
        cell, t, vehicles = rules[tile].raised_by
        g = (tile[0] * per_tile + cell[0], tile[1] * per_tile + cell[1])
        print(f'  t_{tile[0]:+05d}_{tile[1]:+05d} sub-cell {cell} at {t:.0f} s by {vehicles}: '
              f'{dict(things.get(g, {})) or "nothing mapped (traffic, or the lane itself)"}')
    changed_cells = collections.defaultdict(list)
    for what, fp in changes(world):
        for c in cells_of(fp, sub):
            changed_cells[c].append(what)
    print('misses among the judged tiles (tile, changed things, counted reports in changed sub-cells by vehicle):')
    for tile in sorted(t for t in judged & observed if t in changed and t not in flagged):
        seen = collections.Counter()
        stale = collections.Counter()
        rule = rules.get(tile)
        for cell, q in (rule.cells.items() if rule else []):
            g = (tile[0] * per_tile + cell[0], tile[1] * per_tile + cell[1])
            if g not in changed_cells:
                continue
            for vehicle, _, _, is_stale in q:
                seen[vehicle] += 1
                stale[vehicle] += is_stale
        print(f'  t_{tile[0]:+05d}_{tile[1]:+05d} {changed[tile]} changed: ' +
              (', '.join(f'{v} {stale[v]}/{seen[v]} stale' for v in sorted(seen)) or 'no counted report'))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--world', required=True)
    ap.add_argument('--sim', required=True, help='drive directory with IGVnn/ground_truth.tum')
    ap.add_argument('--evidence', nargs='+', required=True, help='IGVnn=FILE.csv')
    ap.add_argument('--count', default='unoccupied', choices=['unoccupied', 'unexplained'],
                    help='unexplained count: unoccupied (no plane, no map point) or unexplained (no plane)')
    ap.add_argument('--cell', type=float, default=10.0, help='[m] sub-cell edge')
    # The monitor's MapStaleParams defaults.
    ap.add_argument('--cell-min-points', type=int, default=40)
    ap.add_argument('--cell-min-unexplained', type=int, default=20)
    ap.add_argument('--share-raise', type=float, default=0.4)
    ap.add_argument('--min-stale-ratio', type=float, default=0.2)
    ap.add_argument('--min-vehicles', type=int, default=2)
    ap.add_argument('--one-vehicle-reports', type=int, default=5)
    ap.add_argument('--one-vehicle-span-s', type=float, default=4.0)
    ap.add_argument('--window-s', type=float, default=600.0)
    ap.add_argument('--judged-points', type=int, default=200)
    ap.add_argument('--judged-vehicles', type=int, default=2)
    ap.add_argument('--json', help='write the scores here')
    ap.add_argument('--explain', action='store_true', help='list the false alarms and the judged misses')
    a = ap.parse_args()
    evidence = [tuple(e.split('=', 1)) for e in a.evidence]
    world = json.load(open(a.world))
    changed = changed_tiles(world)
    observed = observed_tiles(a.sim, [v for v, _ in evidence])
    rules, totals = replay(load_reports(evidence, a.cell, a.count), a)
    judged = {t for t, by in totals.items() if sum(n >= a.judged_points for n in by.values()) >= a.judged_vehicles}
    flagged = {t for t, r in rules.items() if r.active}
    result = score(flagged, changed, observed, judged)
    result['params'] = {k: v for k, v in vars(a).items() if k not in ('evidence', 'json', 'explain')}
    print(json.dumps(result, indent=1))
    if a.explain:
        explain(world, rules, flagged, changed, judged, observed, a)
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(result, f, indent=1)


if __name__ == '__main__':
    main()
