#!/usr/bin/env python3
"""`roadrig report paper` as a user runs it: report.html holds every figure of docs/model.md 12.2 /
11.7 (img tags of existing 1000x600 PNGs with their data drawn) and every table; the tables are
the values `roadrig sweep` gives for the same sweep file, to the bit; every claim row of 11.7 is
judged on every series it names, and each verdict (holds or not, endpoints or not) is recomputed
here from the table's numbers by the test form of 11.7 and compared with what the page says.
Then usage errors (exit 2), another claims file (--claims; a broken one is exit 2) and no
gnuplot (exit 1)."""

import argparse
import csv
import html.parser
import os
import re
import shutil
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from figure_check import FIRST_CURVE_RGB, count_pixels, read_png

K = ['k_both', 'kf_only', 'kr_only']
# docs/model.md 11.7, transcribed: (direction, test form, series (scenario, sweep, metric)). Yaw is
# psi(T_end) for the step and max |psi| for the lane change.
CLAIMS = {
    'c01': ('falls', 'monotonic', [(s, k, 'max_roll_deg') for s in ('step', 'lc') for k in K]),
    'c02': ('falls', 'monotonic', [(s, k, 'max_pitch_deg') for s in ('step', 'lc') for k in K]),
    'c03': ('rises', 'monotonic', [('step', k, 'yaw_end_deg') for k in K] +
            [('lc', k, 'max_abs_yaw_deg') for k in K]),
    'c04': ('rises', 'monotonic', [(s, 'k_both', 'max_ay_m_per_s2') for s in ('step', 'lc')]),
    'c05': ('falls', 'monotonic', [(s, 'k_both', 'max_az_m_per_s2') for s in ('step', 'lc')]),
    'c06': ('falls', 'endpoints', [('step', 'c_both', 'max_roll_deg')]),
    'c07': ('falls', 'monotonic', [(s, 'c_both', 'max_pitch_deg') for s in ('step', 'lc')]),
    'c08': ('rises', 'monotonic', [('step', 'c_both', 'yaw_end_deg')]),
    'c09': ('falls', 'monotonic', [(s, 'k_both', 'max_v_m_per_s') for s in ('step', 'lc')]),
    'c10': ('falls', 'monotonic', [('lc', 'c_both', 'max_roll_deg')]),
    'c11': ('rises', 'monotonic', [('pit', 'ktf', 'max_roll_deg')]),
    'c12': ('rises', 'monotonic', [('pit', 'ktf', 'max_abs_yaw_deg'), ('pit', 'ktf', 'yaw_end_deg')]),
    'c13': ('rises', 'endpoints', [('pit', 'ktf', 'max_abs_y_m')]),
    'c14': ('rises', 'endpoints', [('pit', 'ktf', 'max_ay_m_per_s2'),
                                   ('pit', 'ktf', 'max_az_m_per_s2')]),
    'c15': ('rises', 'monotonic', [('pit', 'kf_only', 'max_roll_deg')]),
    'c16': ('rises', 'monotonic', [('pit', s, 'max_roll_deg') for s in ('k_both', 'kr_only', 'c_both')]),
    'c17': ('rises', 'monotonic', [('pit', s, 'max_pitch_deg') for s in ('k_both', 'kf_only')]),
    'c18': ('rises', 'monotonic', [('pit', s, 'max_az_m_per_s2') for s in ('k_both', 'kr_only')]),
}
# The figures the page must have (Figs 5-12 for both manoeuvres, 14-15 for the pit), found by
# their captions; the caption names the scenario.
MANOEUVRES = {'step steer': 'step', 'lane change': 'lc', 'pit': 'pit'}
FIGURES = [(n, m) for n in (5, 6, 7, 8, 9, 10, 11, 12) for m in ('step steer', 'lane change')] + \
          [(n, 'pit') for n in (14, 15)]
MARGIN = 1e-6


def fail(message):
    print('FAIL: ' + message)
    sys.exit(1)


def run(cmd, env=None):
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    return p.returncode, p.stdout, p.stderr


class Page(html.parser.HTMLParser):
    """The sections of report.html: caption, images, tables (header cells and data-v rows) and
    verdict paragraphs (attributes and the text of their spans)."""

    def __init__(self):
        super().__init__()
        self.sections, self.tally, self._in = [], '', []
        self._cell = self._verdict = self._span = None
        self._text = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self._in.append(tag)
        if tag == 'section':
            self.sections.append({'id': a.get('id'), 'caption': '', 'imgs': [], 'tables': [],
                                  'verdicts': []})
        section = self.sections[-1] if self.sections and 'section' in self._in else None
        if section is None:
            if tag == 'p' and a.get('class') == 'tally':
                self._text = 'tally'
            return
        if tag == 'h2':
            self._text = 'caption'
        elif tag == 'img':
            section['imgs'].append(a)
        elif tag == 'table':
            section['tables'].append({'figure': a.get('data-figure'), 'head': [], 'rows': []})
        elif tag == 'tr' and section['tables']:
            section['tables'][-1]['rows'].append([])
        elif tag == 'th':
            section['tables'][-1]['head'].append(a.get('data-series') or a.get('data-role'))
        elif tag == 'td' and section['tables']:
            section['tables'][-1]['rows'][-1].append(a.get('data-v'))
        elif tag == 'p' and a.get('class') == 'verdict':
            self._verdict = dict(a, outcome='', endpoints=None)
            section['verdicts'].append(self._verdict)
        elif tag == 'span' and self._verdict is not None:
            self._span = a.get('class', '').split()[0]
            self._verdict[self._span] = ''

    def handle_endtag(self, tag):
        while self._in and self._in.pop() != tag:
            pass
        if tag == 'h2' or (tag == 'p' and self._text == 'tally'):
            self._text = None
        if tag == 'span':
            self._span = None
        if tag == 'p':
            self._verdict = None

    def handle_data(self, data):
        if self._text == 'caption':
            self.sections[-1]['caption'] += data
        elif self._text == 'tally':
            self.tally += data
        elif self._span is not None:
            self._verdict[self._span] += data


def step_ok(a, b, rises):
    d = (b - a) if rises else (a - b)
    return d > MARGIN * max(abs(a), abs(b))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--bin', required=True)
    parser.add_argument('--work', required=True)
    parser.add_argument('--sweep', required=True)
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    out = os.path.join(args.work, 'report')

    code, stdout, stderr = run([args.bin, 'report', 'paper', '--out', out, '--jobs', '2'])
    if code != 0:
        fail(f'report paper: exit {code}\n{stdout}\n{stderr}')
    code, _, stderr = run([args.bin, 'sweep', args.sweep, '--jobs', '2', '--out',
                           os.path.join(args.work, 'sweep')])
    if code != 0:
        fail(f'sweep: exit {code}\n{stderr}')

    # The sweep's own values: (scenario, sweep) -> rows in case order, and the damping baseline.
    cases = {}
    with open(os.path.join(args.work, 'sweep', 'results.csv')) as f:
        for row in csv.DictReader(f):
            settings = dict(s.split('=') for s in row['settings'].split(';'))
            cases.setdefault((row['scenario'], row['sweep']), []).append((settings, row))
    vehicle = open(os.path.join(os.path.dirname(args.sweep), '..', 'vehicles',
                                'paper_table1.yaml')).read()
    cf0 = float(re.search(r'^cf_n_s_per_m:\s*([\d.]+)', vehicle, re.M).group(1))
    factor = {'k_both': lambda s: float(s['vehicle.kf_n_per_m']) / 1000,
              'kf_only': lambda s: float(s['vehicle.kf_n_per_m']) / 1000,
              'kr_only': lambda s: float(s['vehicle.kr_n_per_m']) / 1000,
              'c_both': lambda s: float(s['vehicle.cf_n_s_per_m']) / cf0,
              'ktf': lambda s: float(s['vehicle.ktf_n_m_per_rad'])}

    page = Page()
    page.feed(open(os.path.join(out, 'report.html')).read())
    for number, manoeuvre in FIGURES:
        if not any(s['caption'].startswith(f'Fig {number}, {manoeuvre}:') for s in page.sections):
            fail(f'no figure "Fig {number}, {manoeuvre}" in report.html')

    series_values = {}  # (scenario, sweep, metric) -> (x, y) read from the page
    verdicts = []
    for s in page.sections:
        scenario = MANOEUVRES[s['caption'].split(':')[0].rsplit(', ', 1)[1]]
        if len(s['imgs']) != 1 or len(s['tables']) != 1:
            fail(f"{s['id']}: {len(s['imgs'])} images and {len(s['tables'])} tables")
        png = os.path.join(out, s['imgs'][0]['src'])
        if not os.path.isfile(png):
            fail(f'{png}: the img tag points to no file')
        width, height, bpp, pixels = read_png(png)
        if (width, height) != (1000, 600):
            fail(f'{png} is {width}x{height}')
        if count_pixels(bpp, pixels) < 0.01 * width * height:
            fail(f'{png} is blank')
        if count_pixels(bpp, pixels, near=FIRST_CURVE_RGB) < 150:
            fail(f'{png}: no line of the first series')
        table = s['tables'][0]
        if table['head'][0] != 'x' or len(table['rows']) < 2:
            fail(f"{s['id']}: table head {table['head']}, {len(table['rows'])} rows")
        body = [r for r in table['rows'][1:]]
        x = [float(r[0]) for r in body]
        with open(os.path.join(out, s['id'] + '.csv')) as f:
            figure_csv = list(csv.reader(f))[1:]
        for col, key in enumerate(table['head'][1:], 1):
            sweep, metric = key.split(':')
            y = [float(r[col]) for r in body]
            if [float(r[col]) for r in figure_csv] != y or [float(r[0]) for r in figure_csv] != x:
                fail(f"{s['id']}.csv differs from its table in {key}")
            # The table is the sweep's values, to the bit, in ascending factor.
            want = sorted((factor[sweep](st), float(row[metric])) for st, row in
                          cases[(scenario, sweep)])
            if list(zip(x, y)) != want:
                fail(f"{s['id']} {key}: table {list(zip(x, y))}, sweep {want}")
            series_values[(scenario, sweep, metric)] = (x, y)
        for v in s['verdicts']:
            verdicts.append((scenario, v))

    # Every claim on every series it names, and nothing else.
    seen = {(v['data-claim'], scenario, *v['data-series'].split(':')) for scenario, v in verdicts}
    wanted = {(c, *key) for c, (_, _, keys) in CLAIMS.items() for key in keys}
    if seen != wanted or len(verdicts) != len(wanted):
        fail(f'verdicts: missing {sorted(wanted - seen)}, extra {sorted(seen - wanted)}')
    holding = 0
    for scenario, v in verdicts:
        claim = v['data-claim']
        direction, form, _ = CLAIMS[claim]
        sweep, metric = v['data-series'].split(':')
        x, y = series_values[(scenario, sweep, metric)]
        rises = direction == 'rises'
        steps = [step_ok(a, b, rises) for a, b in zip(y, y[1:])]
        holds, ends = all(steps), step_ok(y[0], y[-1], rises)
        holding += holds
        what = f'{claim} {scenario} {sweep} {metric} {y}'
        if v['data-trend'] != direction or v['data-test'] != form:
            fail(f"{what}: page says {v['data-trend']} / {v['data-test']}")
        if (v['data-holds'] == 'yes') != holds or v['outcome'].startswith('holds:') != holds:
            fail(f"{what}: holds is {holds}, the page says {v['data-holds']}: {v['outcome']}")
        if not holds and not v['outcome'].startswith('does not hold: '):
            fail(f"{what}: {v['outcome']}")
        if not holds and any(steps):  # a mixed series: each failing step is named
            for i, ok in enumerate(steps):
                if not ok and f' and {x[i + 1]:g}' not in v['outcome']:
                    fail(f"{what}: step {x[i]:g} -> {x[i + 1]:g} not named in: {v['outcome']}")
        if form == 'endpoints':
            if v['endpoints'] is None or v['endpoints'].startswith('endpoints agree') != ends:
                fail(f"{what}: endpoints agree is {ends}; the page: {v['endpoints']}")
        elif v['endpoints'] is not None:
            fail(f'{what}: an endpoint verdict on a monotonic claim')
    if not page.tally.startswith(f'{holding} of {len(verdicts)} series hold'):
        fail(f'tally "{page.tally}", recomputed {holding} of {len(verdicts)}')

    # Bad usage and no gnuplot.
    for bad in (['report', 'nosuch'], ['report', 'paper', '--jobs', '0']):
        code, _, stderr = run([args.bin] + bad)
        if code != 2:
            fail(f'{bad}: exit {code}, expected 2\n{stderr}')
    # --claims: another claims file is judged instead of report/paper_claims.yaml; a broken one
    # is refused (exit 2) naming the file and the key.
    claims = os.path.join(args.work, 'claims.yaml')
    one_claim = ('claims:\n  - {id: c11, statement: s, scope: s, trend: %s, test: monotonic,\n'
                 '     series: [{scenario: pit, sweep: ktf, metric: max_roll_deg}]}\n')
    with open(claims, 'w') as f:
        f.write(one_claim % 'up')
    code, _, stderr = run([args.bin, 'report', 'paper', '--claims', claims, '--out',
                           os.path.join(args.work, 'bad_claims')])
    if code != 2 or f"{claims}: claims[0].trend: 'up' is not one of: rises, falls" not in stderr:
        fail(f'report with a bad claims file: exit {code}\n{stderr}')
    with open(claims, 'w') as f:
        f.write(one_claim % 'rises')
    code, stdout, stderr = run([args.bin, 'report', 'paper', '--claims', claims, '--out',
                                os.path.join(args.work, 'one_claim'), '--jobs', '2'])
    if code != 0 or ' of 1 series hold' not in stdout or 'c11 pit  ktf' not in stdout:
        fail(f'report with one claim: exit {code}\n{stdout}\n{stderr}')
    code, _, stderr = run([args.bin, 'report', 'paper', '--out', os.path.join(args.work, 'x')],
                          env={'PATH': '/nonexistent'})
    if code != 1 or "cannot run 'gnuplot " not in stderr:
        fail(f'report without gnuplot: exit {code}\n{stderr}')
    shutil.rmtree(args.work)
    print(f'ok: {holding} of {len(verdicts)} series hold')


if __name__ == '__main__':
    main()
