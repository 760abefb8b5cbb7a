#!/usr/bin/env python3
"""`roadrig plot` on real traces (the step steer and the pit, run here with `roadrig run`):
every figure is written as a 1000x600 PNG with ink of its first curve, and every curve of every
SVG, read back through the SVG's own axis tics, is the trace column it claims to be, in the unit
it claims, at every row; the trajectory has equal scales. Then the bad inputs: no trace (exit 2,
the file named), a trace without a column (exit 2, file and column named), a summary that does
not belong to the trace (exit 2, unless --scenario gives the speed), and no gnuplot (exit 1)."""

import argparse
import json
import math
import os
import shutil
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from figure_check import FIRST_CURVE_RGB, SvgPlot, count_pixels, read_png

DEG = 180.0 / math.pi

# What each figure must show: its x column, and per curve its key title, axis and value of a
# trace row (r: the row by column name, V: the forward speed). This is the specification of
# `roadrig plot` (docs/model.md 9), written out independently of report/trace_plot.cc.
FIGURES = {
    'roll': ('t', [('roll phi', 'y', lambda r, V: r['phi'] * DEG)]),
    'pitch': ('t', [('pitch theta', 'y', lambda r, V: r['theta'] * DEG)]),
    'yaw': ('t', [('yaw psi', 'y', lambda r, V: r['psi'] * DEG)]),
    'yaw_rate_sideslip': ('t', [
        ('yaw rate r (left axis)', 'y', lambda r, V: r['r'] * DEG),
        ('sideslip beta (right axis)', 'y2', lambda r, V: math.atan2(r['v'], V) * DEG)]),
    'acceleration': ('t', [
        ('lateral a_y at O (left axis)', 'y', lambda r, V: r['ay']),
        ('vertical a_z of the sprung CG (right axis)', 'y2', lambda r, V: r['zdd'])]),
    'trajectory': ('X', [('path of O', 'y', lambda r, V: r['Y'])]),
    'tyre_loads': ('t', [(f'Fz{i} {w}', 'y', lambda r, V, i=i: r[f'Fz{i}'])
                         for i, w in enumerate(['front right', 'front left', 'rear right',
                                                'rear left'], 1)]),
    'lateral_forces': ('t', [(f'Fy{i} {w}', 'y', lambda r, V, i=i: r[f'Fy{i}'])
                             for i, w in enumerate(['front right', 'front left', 'rear right',
                                                    'rear left'], 1)]),
    'inputs': ('t', [('delta (left axis)', 'y', lambda r, V: r['delta'] * DEG)] +
               [(f'u{i} {w} (right axis)', 'y2', lambda r, V, i=i: r[f'u{i}'] * 1000)
                for i, w in enumerate(['front right', 'front left', 'rear right',
                                       'rear left'], 1)]),
}

# A curve read back from the SVG must lie within this fraction of its axis's tic span of the
# trace value, at every row. The SVG rounds pixels to 0.01 of a ~500 px axis (2e-5); a wrong
# column, a wrong unit (rad for deg) or a wrong speed V in the sideslip is off by far more.
TOLERANCE = 2e-3


def run(cmd, env=None):
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    return p.returncode, p.stdout, p.stderr


def fail(message):
    print('FAIL: ' + message)
    sys.exit(1)


def expect(code, wanted, out, err, what, in_err=None):
    if code != wanted:
        fail(f'{what}: exit {code}, expected {wanted}\nstdout:\n{out}\nstderr:\n{err}')
    if in_err is not None and in_err not in err:
        fail(f'{what}: stderr lacks {in_err!r}:\n{err}')


def read_trace(path):
    with open(path) as f:
        header = f.readline().strip().split(',')
        return [dict(zip(header, map(float, line.split(',')))) for line in f if line.strip()]


def check_figures(roadrig, run_dir):
    code, out, err = run([roadrig, 'plot', run_dir])
    expect(code, 0, out, err, 'roadrig plot ' + run_dir)
    rows = read_trace(os.path.join(run_dir, 'trace.csv'))
    speed = json.load(open(os.path.join(run_dir, 'summary.json')))['scenario']['speed_mps']
    plots = os.path.join(run_dir, 'plots')
    for name, (x_column, curves) in FIGURES.items():
        for ext in ('png', 'svg'):
            path = os.path.join(plots, f'{name}.{ext}')
            if f'wrote {path}' not in out.splitlines():
                fail(f'stdout does not name {path}:\n{out}')
            if not os.path.isfile(path):
                fail(f'missing {path}')
        width, height, bpp, pixels = read_png(os.path.join(plots, name + '.png'))
        if (width, height) != (1000, 600):
            fail(f'{name}.png is {width}x{height}, not 1000x600')
        ink = count_pixels(bpp, pixels)
        # Axes, tics and labels alone are a few thousand pixels; the threshold asks for more
        # than a blank frame, and the first curve's colour for more than its key sample (about
        # 100 pixels): its data line.
        if ink < 0.01 * width * height:
            fail(f'{name}.png is blank: {ink} pixels differ from white')
        violet = count_pixels(bpp, pixels, near=FIRST_CURVE_RGB)
        if violet < 400:
            fail(f'{name}.png: {violet} pixels of the first curve colour, the data line is not there')

        svg = SvgPlot(os.path.join(plots, name + '.svg'))
        if [t for t, _ in svg.curves] != [c[0] for c in curves]:
            fail(f'{name}.svg curves {[t for t, _ in svg.curves]}, expected {[c[0] for c in curves]}')
        for (title, axis, value), (_, points) in zip(curves, svg.curves):
            if len(points) != len(rows):
                fail(f'{name}.svg {title!r}: {len(points)} points for {len(rows)} trace rows')
            for got, want, ax in ((svg.values(points, 'x'), [r[x_column] for r in rows], 'x'),
                                  (svg.values(points, axis), [value(r, speed) for r in rows], axis)):
                worst = max(abs(g - w) for g, w in zip(got, want))
                if worst > TOLERANCE * svg.spans[ax]:
                    fail(f'{name}.svg {title!r}: {ax} is off the trace by {worst:.6g} '
                         f'(axis span {svg.spans[ax]:.6g})')
        if name == 'trajectory':
            ax, ay = abs(svg.axes['x'][0]), abs(svg.axes['y'][0])
            if abs(ax / ay - 1) > 0.01:
                fail(f'trajectory: {1 / ax:.6g} px per metre on X, {1 / ay:.6g} on Y')
    return rows


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--bin', required=True)
    parser.add_argument('--work', required=True)
    parser.add_argument('--scenario', action='append', required=True)
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)

    runs = []
    for scenario in args.scenario:
        run_dir = os.path.join(args.work, os.path.basename(scenario).removesuffix('.yaml'))
        code, out, err = run([args.bin, 'run', scenario, '--out', run_dir, '--quiet'])
        expect(code, 0, out, err, 'roadrig run ' + scenario)
        check_figures(args.bin, run_dir)
        runs.append((scenario, run_dir))
    scenario, run_dir = runs[0]

    missing = os.path.join(args.work, 'no_such_run')
    code, out, err = run([args.bin, 'plot', missing])
    expect(code, 2, out, err, 'plot of a missing folder', missing + '/trace.csv: no such file')

    # A trace whose zdd column is named otherwise.
    renamed = os.path.join(args.work, 'renamed')
    os.makedirs(renamed)
    with open(os.path.join(run_dir, 'trace.csv')) as f:
        header, body = f.readline(), f.read()
    with open(os.path.join(renamed, 'trace.csv'), 'w') as f:
        f.write(header.replace(',zdd,', ',a_z,') + body)
    code, out, err = run([args.bin, 'plot', renamed, '--scenario', scenario])
    expect(code, 2, out, err, 'plot without zdd', renamed + "/trace.csv: no column 'zdd'")

    # The summary of another trace: its speed is not trusted; --scenario gives it.
    other = os.path.join(args.work, 'other')
    os.makedirs(other)
    shutil.copy(os.path.join(run_dir, 'summary.json'), other)
    with open(os.path.join(other, 'trace.csv'), 'w') as f:
        f.write(header + ''.join(body.splitlines(True)[:-1]))  # one row short
    code, out, err = run([args.bin, 'plot', other])
    expect(code, 2, out, err, 'plot with a foreign summary', 'trace_csv_sha256')
    code, out, err = run([args.bin, 'plot', other, '--scenario', scenario])
    expect(code, 0, out, err, 'plot with --scenario')
    if 'as given by --scenario' not in out:
        fail('the speed did not come from --scenario:\n' + out)

    # gnuplot not on PATH: exit 1 with the command named.
    code, out, err = run([args.bin, 'plot', run_dir], env={'PATH': '/nonexistent'})
    expect(code, 1, out, err, 'plot without gnuplot', "cannot run 'gnuplot ")

    shutil.rmtree(args.work)
    print('ok')


if __name__ == '__main__':
    main()
