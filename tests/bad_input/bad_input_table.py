#!/usr/bin/env python3
"""Every class of bad input the experiment binaries are given
(docs/architecture.md, section 5: "Bad input"), run for real, and the table of what each gets.

  bad_input_table.py --bin BUILD/bin --check tests/BAD_INPUT.md   (ctest)
  bad_input_table.py --bin BUILD/bin --write tests/BAD_INPUT.md   (regenerate)

Each case runs one binary and requires: exit code 2, a message on stderr
containing the case's excerpt (which names the flag, key, file or line), no
output directory or file written, nothing on stdout. The table shows the
class, the input and the first line of the message that carries the excerpt
(temporary and source paths shortened). --check fails when any case fails or
the committed table differs from the one the run produced.
"""
import argparse
import copy
import json
import os
import re
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import monte_carlo_cases  # noqa: E402

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REGULATION = os.path.join(SOURCE, 'experiments', 'scenarios', 'regulation.json')
STANDARD = os.path.join(SOURCE, 'experiments', 'campaigns', 'standard.json')


def edited(path_value_pairs=(), delete=(), text=None, base=REGULATION):
    """A scenario (or with base=STANDARD a campaign): the base file with keys set (JSON pointer-ish 'a/b/0') or
    deleted; or raw text."""
    def make():
        if text is not None:
            return text
        with open(base) as f:
            s = json.load(f)
        for path, value in path_value_pairs:
            *parents, last = path.split('/')
            node = s
            for p in parents:
                node = node[int(p)] if isinstance(node, list) else node[p]
            if isinstance(node, list):
                node[int(last)] = value
            else:
                node[last] = value
        for path in delete:
            *parents, last = path.split('/')
            node = s
            for p in parents:
                node = node[p]
            del node[last]
        return json.dumps(s, indent=1)
    return make


# Matrix files of the scalar problem a = b = q = r = 1 (riccati_solve).
GOOD = {'a.txt': '1\n', 'b.txt': '1\n', 'q.txt': '1\n', 'r.txt': '1\n'}


def riccati(extra, files=None, solver='backward-rk4', horizon='1', replace=None):
    """riccati_solve arguments: the scalar problem with `replace` = {flag: file name} swapped in."""
    paths = {'--A': 'a.txt', '--B': 'b.txt', '--Q': 'q.txt', '--R': 'r.txt'}
    paths.update(replace or {})
    args = ['--solver', solver] if solver else []
    if horizon is not None:
        args += ['--horizon', horizon]
    for flag, name in paths.items():
        if name is not None:
            args += [flag, '@TMP@/' + name]
    return args + extra, dict(GOOD, **(files or {}))


# (class, binary, args, files {name: text or f(tmp) -> text}, scenario maker or None, expected excerpt,
#  setup [args of the same binary, run first; must succeed])
# @TMP@ is a fresh directory; @SCENARIO@ the written scenario (or campaign). Files are written after the setup
# runs (so they can edit what a setup run wrote); then everything below @TMP@ is snapshotted and must be
# unchanged after the case ran.
CASES = []


def case(cls, binary, args, excerpt, files=None, scenario=None, setup=()):
    CASES.append((cls, binary, args, files or {}, scenario, excerpt, list(setup)))


# ---- command-line flags of the scenario experiments (shared plumbing) ----
for binary in ['regulation', 'cobra', 'ambiguities']:
    case('unknown flag', binary, ['--no-such-flag'], 'The following argument was not expected: --no-such-flag')
case('flag without its value', 'regulation', ['--solver'], '--solver')
case('unknown solver name (flag)', 'regulation', ['--solver', 'euler'],
     '--solver: unknown riccati solver "euler"; valid choices: backward-cvode')
case('unknown solver name (flag)', 'regulation', ['--orientation-solver', 'euler'],
     '--orientation-solver: unknown riccati solver "euler"; valid choices:')
case('unknown integrator name (flag)', 'regulation', ['--integrator', 'euler'],
     '--integrator: unknown integrator "euler"; valid choices: cvode, rk4')
case('unknown controller name (flag)', 'cobra', ['--controller', 'sddre', '--controller', 'lqr'],
     '--controller: unknown controller "lqr"; valid choices:')
case('unknown solver option (flag)', 'regulation', ['--solver-option', 'no_such_key=1'],
     '--solver-option: solver option no_such_key=1: riccati solver "lyapunov-negative" has no option "no_such_key"; '
     'its options: care_method')
case('solver option without a value (flag)', 'regulation', ['--solver-option', 'max_step_s'],
     '--solver-option: solver option "max_step_s": expected KEY=VALUE')
case('solver option out of range (flag)', 'regulation', ['--solver', 'backward-rk4', '--solver-option', 'max_step_s=-1'],
     'solver option max_step_s=-1: must be a finite number > 0')
case('plugin file missing', 'regulation', ['--plugin', '@TMP@/none.so'], 'plugin <tmp>/none.so: no such file')
case('plugin not a shared library', 'regulation', ['--plugin', '@TMP@/not_a_plugin.so'],
     'not_a_plugin.so: cannot be loaded', files={'not_a_plugin.so': 'x\n'})
case('--out is an existing file', 'regulation', ['--out', '@TMP@/a_file'],
     'exists and is not a directory', files={'a_file': 'x\n'})
case('unknown reading (flag)', 'regulation', ['--variant', 'b_t_nonsense'],
     '--variant: unknown reading "b_t_nonsense"; valid choices: a_o_exact_half, b_t_literal')
case('--out holds another experiment\'s run', 'cobra', ['--out', '@TMP@/run'],
     'holds a run of regulation, not cobra; choose another --out, or pass --force',
     files={'run/provenance.json': '{"experiment": "regulation", "files": ["table.csv"]}\n', 'run/table.csv': 'a\n'})
case('--out holds files no run wrote', 'regulation', ['--out', '@TMP@/mine'],
     'holds files no run\'s manifest (provenance.json "files") lists: notes.txt', files={'mine/notes.txt': 'x\n'})
case('--out below an existing file', 'ambiguities', ['--out', '@TMP@/a_file/sub'],
     'a_file is not a directory', files={'a_file': 'x\n'})

# ---- scenario files ----
S = '@SCENARIO@'
case('scenario file missing', 'regulation', ['--scenario', '@TMP@/none.json'], 'none.json: cannot be read')
case('scenario file empty', 'regulation', ['--scenario', S], 'not valid JSON', scenario=edited(text=''))
case('scenario not JSON (truncated)', 'regulation', ['--scenario', S], 'not valid JSON: [json.exception.parse_error',
     scenario=edited(text='{"name": "x", "plant": {'))
case('scenario not an object', 'regulation', ['--scenario', S], '/: must be an object, got array',
     scenario=edited(text='[1, 2]'))
case('missing key', 'regulation', ['--scenario', S], '/plant/mass_kg: missing key',
     scenario=edited(delete=['plant/mass_kg']))
case('unknown key (typo)', 'regulation', ['--scenario', S], '/plant/mass_gk: unknown key',
     scenario=edited([('plant/mass_gk', 1.0)]))
case('wrong type', 'regulation', ['--scenario', S], '/tf_s: must be a number, got string "10"',
     scenario=edited([('tf_s', '10')]))
case('wrong array length', 'regulation', ['--scenario', S], '/initial_state/position_m: must have 3 entries, got 2',
     scenario=edited([('initial_state/position_m', [0, 0])]))
case('array entry of the wrong type', 'regulation', ['--scenario', S],
     '/sddre/translation/Q_diag/2: must be a number, got null', scenario=edited([('sddre/translation/Q_diag/2', None)]))
case('non-finite number (overflowing literal)', 'regulation', ['--scenario', S],
     'key "mass_kg", number 1e999: must be finite',
     scenario=lambda: edited()().replace('"mass_kg": 0.468', '"mass_kg": 1e999'))
case('out of range: must be > 0', 'regulation', ['--scenario', S], '/tf_s: must be > 0, got -1',
     scenario=edited([('tf_s', -1)]))
case('out of range: R entry must be > 0', 'regulation', ['--scenario', S],
     '/sddre/orientation/R_diag/1: must be > 0, got 0', scenario=edited([('sddre/orientation/R_diag/1', 0)]))
case('out of range: must be >= 0', 'regulation', ['--scenario', S], '/pd/kd_orientation/0: must be >= 0, got -0.5',
     scenario=edited([('pd/kd_orientation/0', -0.5)]))
case('out of range: log rate above control rate', 'regulation', ['--scenario', S],
     '/log_rate_hz: must not exceed control_rate_hz', scenario=edited([('log_rate_hz', 2000)]))
case('out of range: too many control steps', 'regulation', ['--scenario', S],
     '/tf_s: tf_s * control_rate_hz = 1e+12 control steps', scenario=edited([('tf_s', 1e9)]))
case('out of range: no control step', 'regulation', ['--scenario', S],
     '/tf_s: tf_s * control_rate_hz = 1e-07 control steps', scenario=edited([('tf_s', 1e-10)]))
case('out of range: integrator step too fine', 'regulation', ['--scenario', S],
     '/integrator_max_step_s: must be >= 1e-6 control periods, got 1e-12', scenario=edited([('integrator_max_step_s', 1e-12)]))
case('out of range: pitch override ends before it starts', 'cobra', ['--scenario', S],
     '/pitch_override/end_s: must be >= start_s',
     scenario=edited([('pitch_override', {'start_s': 2, 'end_s': 1, 'pitch_rad': 1})]))
case('empty name list', 'regulation', ['--scenario', S], '/controllers: must be a non-empty array of strings',
     scenario=edited([('controllers', [])]))
case('unknown controller name (scenario)', 'regulation', ['--scenario', S],
     '/controllers/1: unknown controller "lqr"; valid choices:', scenario=edited([('controllers', ['pd', 'lqr'])]))
case('unknown solver name (scenario)', 'regulation', ['--scenario', S],
     '/sddre/translation_solver: unknown riccati solver "euler"; valid choices:',
     scenario=edited([('sddre/translation_solver', 'euler')]))
case('unknown reading (scenario)', 'regulation', ['--scenario', S],
     '/variants/0: unknown reading "literal"; valid choices:', scenario=edited([('variants', ['literal'])]))
case('unknown solver option (scenario)', 'regulation', ['--scenario', S],
     '/sddre/solver_options: solver option no_such_key=1: riccati solver "lyapunov-negative" has no option',
     scenario=edited([('sddre/solver_options', {'no_such_key': 1})]))
case('unknown integrator name (scenario)', 'regulation', ['--scenario', S],
     '/integrator: unknown integrator "euler"; valid choices: cvode, rk4', scenario=edited([('integrator', 'euler')]))

# ---- the study binaries (own flags) ----
for binary in ['riccati_accuracy', 'integrator_study', 'closed_loop_matrix']:
    case('unknown flag', binary, ['--no-such-flag'], 'The following argument was not expected: --no-such-flag')
    case('--out is an existing file', binary, ['--out', '@TMP@/a_file'], 'exists and is not a directory',
         files={'a_file': 'x\n'})
case('unknown solver name (flag)', 'riccati_accuracy', ['--solver', 'euler'],
     '--solver: unknown riccati solver "euler"; valid choices:')
case('unknown solver name (flag)', 'closed_loop_matrix', ['--solver', 'euler'],
     '--solver: unknown riccati solver "euler"; valid choices:')
case('unknown integrator name (flag)', 'closed_loop_matrix', ['--integrator', 'euler'],
     '--integrator: unknown integrator "euler"; valid choices:')
case('out of range integer', 'closed_loop_matrix', ['--gain-samples', '0'], '--gain-samples: Value 0 not in range 1 to 1000')
case('not a number', 'closed_loop_matrix', ['--gain-samples', 'many'], '--gain-samples: Value many not in range')
case('unknown solver option (flag)', 'riccati_accuracy', ['--solver', 'lyapunov-negative', '--solver-option', 'max_step_s=1e-3'],
     '--solver-option: solver option max_step_s=1e-3: riccati solver "lyapunov-negative" has no option "max_step_s"')
case('solver option without a value (flag)', 'riccati_accuracy', ['--solver-option', 'care_method'],
     '--solver-option: solver option "care_method": expected KEY=VALUE')
case('unknown solver option (flag)', 'closed_loop_matrix', ['--solver', 'backward-rk4', '--solver-option', 'no_such_key=1'],
     '--solver-option: solver option no_such_key=1: riccati solver "backward-rk4" has no option "no_such_key"')
case('solver option out of range (flag)', 'closed_loop_matrix', ['--solver', 'backward-rk4', '--solver-option', 'max_step_s=0'],
     'solver option max_step_s=0: must be a finite number > 0')

# ---- riccati_solve: flags ----
args, files = riccati([], replace={'--A': None})
case('required flag missing', 'riccati_solve', args, '--A is required', files)
args, files = riccati([], solver='euler')
case('unknown solver name (flag)', 'riccati_solve', args, '--solver: unknown riccati solver "euler"; valid choices:', files)
args, files = riccati(['--solver-option', 'max_subintervals=10'])
case('unknown solver option (flag)', 'riccati_solve', args,
     '--solver-option: solver option max_subintervals=10: riccati solver "backward-rk4" has no option', files)
args, files = riccati([], horizon=None)
case('missing --horizon', 'riccati_solve', args, '--horizon is required for the finite-horizon solver', files)
for value, excerpt in [('-1', 'got -1'), ('nan', 'got nan'), ('inf', 'got inf')]:
    args, files = riccati([], horizon=value)
    case('--horizon negative or non-finite', 'riccati_solve', args,
         '--horizon: must be a finite number >= 0, ' + excerpt, files)
args, files = riccati([], horizon='soon')
case('not a number', 'riccati_solve', args, 'Could not convert: --horizon = soon', files)
args, files = riccati(['--root', 'sideways'], solver='steady-state', horizon=None)
case('unknown --root', 'riccati_solve', args, '--root: sideways not in {stabilizing,anti-stabilizing}', files)
args, files = riccati(['--root', 'stabilizing'])
case('--root without steady-state', 'riccati_solve', args, 'it needs --solver steady-state and no --F', files)
args, files = riccati(['--root', 'stabilizing', '--F', '@TMP@/q.txt'], solver='steady-state', horizon=None)
case('--root with --F', 'riccati_solve', args, 'it needs --solver steady-state and no --F', files)
args, files = riccati(['--method', 'newton'], solver='steady-state', horizon=None)
case('unknown --method', 'riccati_solve', args, '--method: newton not in {auto,schur,pencil,sign}', files)
args, files = riccati(['--method', 'pencil'])
case('--method without steady-state', 'riccati_solve', args, 'selects the CARE method: it needs --solver steady-state',
     files)
args, files = riccati(['--out', '@TMP@/no_dir/k.txt'])
case('--out in a missing directory', 'riccati_solve', args, 'no_dir does not exist', files)
args, files = riccati(['--out', '@TMP@'])
case('--out is a directory', 'riccati_solve', args, ': is a directory', files)

# ---- riccati_solve: matrix files ----
MATRIX_CASES = [
    ('matrix file missing', {'--Q': 'none.txt'}, {}, 'none.txt: cannot open: No such file or directory'),
    ('matrix file empty', {'--Q': 'empty.txt'}, {'empty.txt': ''}, 'empty.txt: no numbers found'),
    ('matrix file only comments', {'--Q': 'c.txt'}, {'c.txt': '# Q\n\n'}, 'c.txt: no numbers found'),
    ('ragged rows', {'--A': 'ragged.txt'}, {'ragged.txt': '1 0\n0\n'},
     'ragged.txt:2: row has 1 entries, but the first row (line 1) has 2 (ragged rows)'),
    ('non-numeric entry', {'--B': 'word.txt'}, {'word.txt': '# B\n one\n'}, "word.txt:2: 'one' (entry 1) is not a number"),
    ('comma separator', {'--B': 'csv.txt'}, {'csv.txt': '1,0\n'}, "csv.txt:1: '1,0' (entry 1) is not a number"),
    ('non-finite entry (nan)', {'--Q': 'nan.txt'}, {'nan.txt': 'nan\n'}, "nan.txt:1: 'nan' (entry 1) is not finite"),
    ('non-finite entry (inf)', {'--R': 'inf.txt'}, {'inf.txt': '\n-inf\n'}, "inf.txt:2: '-inf' (entry 1) is not finite"),
    ('entry overflows a double', {'--A': 'big.txt'}, {'big.txt': '1e999\n'}, "big.txt:1: '1e999' (entry 1) overflows a double"),
    ('wrong shape: A not square', {'--A': 'a23.txt'}, {'a23.txt': '1 0 0\n0 1 0\n'},
     'a23.txt: A is 2x3, must be 2x2 (A is the n x n state matrix)'),
    ('wrong shape: B rows', {'--B': 'b21.txt'}, {'b21.txt': '1\n1\n'}, 'b21.txt: B is 2x1, must be 1x1 (B is n x m, n = 1 from'),
    ('wrong shape: Q', {'--Q': 'q22.txt'}, {'q22.txt': '1 0\n0 1\n'}, 'q22.txt: Q is 2x2, must be 1x1'),
    ('wrong shape: R', {'--R': 'r12.txt'}, {'r12.txt': '1 0\n'}, 'r12.txt: R is 1x2, must be 1x1 (R is m x m, m = 1 from'),
    ('wrong shape: F', {'--F': 'f22.txt'}, {'f22.txt': '1 0\n0 1\n'}, 'f22.txt: F is 2x2, must be 1x1'),
    ('R not positive definite', {'--R': 'rneg.txt'}, {'rneg.txt': '-1\n'},
     'r-not-positive-definite: R is not positive definite: min eigenvalue -1'),
    ('Q not symmetric', {'--A': 'a2.txt', '--B': 'b2.txt', '--Q': 'q_asym.txt', '--R': 'r.txt'},
     {'a2.txt': '0 1\n0 0\n', 'b2.txt': '0\n1\n', 'q_asym.txt': '1 1\n0 1\n'}, 'q-not-symmetric-psd: Q is not symmetric'),
    ('Q not positive semidefinite', {'--Q': 'qneg.txt'}, {'qneg.txt': '-2\n'},
     'q-not-symmetric-psd: Q is not positive semidefinite: min eigenvalue -2'),
]
for cls, replace, extra_files, excerpt in MATRIX_CASES:
    extra_args = []
    if '--F' in replace:
        extra_args = ['--F', '@TMP@/' + replace.pop('--F')]
    args, files = riccati(extra_args, files=extra_files, replace=replace)
    case(cls, 'riccati_solve', args, excerpt, files)
# The CARE path (steady-state, no --F) needs Q, R symmetric only (the CARE driver checks them).
args, files = riccati([], files={'a2.txt': '0 1\n0 0\n', 'b2.txt': '0\n1\n', 'q_asym.txt': '1 1\n0 1\n'},
                      solver='steady-state', horizon=None,
                      replace={'--A': 'a2.txt', '--B': 'b2.txt', '--Q': 'q_asym.txt', '--R': 'r.txt'})
case('CARE: Q not symmetric', 'riccati_solve', args, 'Q is not symmetric', files)

# ---- monte_carlo: flags, --resume, merge, campaign files (monte_carlo_cases.py) ----
monte_carlo_cases.add(case, edited, STANDARD, REGULATION)

EXPERIMENTS_WITH_OUT_DIR = {'regulation', 'cobra', 'ambiguities', 'riccati_accuracy', 'integrator_study',
                            'closed_loop_matrix', 'monte_carlo'}


def snapshot(top):
    """Every directory and file below top, with the files' contents."""
    found = {}
    for root, dirs, names in os.walk(top):
        for d in dirs:
            found[os.path.relpath(os.path.join(root, d), top) + '/'] = b''
        for n in names:
            with open(os.path.join(root, n), 'rb') as f:
                found[os.path.relpath(os.path.join(root, n), top)] = f.read()
    return found


def run_case(bin_dir, cls, binary, args, files, scenario, excerpt, setup):
    """Runs one case; returns (table row, problems)."""
    with tempfile.TemporaryDirectory(prefix='qsddre_bad_input_') as tmp:
        problems = []
        for setup_args in setup:
            done = subprocess.run([os.path.join(bin_dir, binary)] + [a.replace('@TMP@', tmp) for a in setup_args],
                                  capture_output=True, text=True, timeout=300)
            if done.returncode != 0:
                problems.append('setup %s: exit code %d: %s' % (' '.join(setup_args), done.returncode, done.stderr))
        for name, text in files.items():
            os.makedirs(os.path.dirname(os.path.join(tmp, name)), exist_ok=True)
            contents = text(tmp) if callable(text) else text  # before open() truncates what it reads
            with open(os.path.join(tmp, name), 'w') as f:
                f.write(contents)
        scenario_path = os.path.join(tmp, 'scenario.json')
        if scenario is not None:
            with open(scenario_path, 'w') as f:
                f.write(scenario())
        out_path = os.path.join(tmp, 'out')
        full = [a.replace('@SCENARIO@', scenario_path).replace('@TMP@', tmp) for a in args]
        if binary in EXPERIMENTS_WITH_OUT_DIR and '--out' not in args:
            full = ['--out', out_path] + full
        if binary == 'riccati_solve' and '--out' not in args:
            out_path = os.path.join(tmp, 'k.txt')  # nothing may create it either
        before = snapshot(tmp)
        try:
            proc = subprocess.run([os.path.join(bin_dir, binary)] + full, capture_output=True, text=True, timeout=60)
        except subprocess.TimeoutExpired as e:  # it started the work instead of refusing
            proc = subprocess.CompletedProcess(e.cmd, -9, e.stdout or '', e.stderr or '')
            proc.stdout = proc.stdout.decode() if isinstance(proc.stdout, bytes) else proc.stdout
            proc.stderr = proc.stderr.decode() if isinstance(proc.stderr, bytes) else proc.stderr
            problems.append('timed out after 60 s: it started working')
        if proc.returncode != 2:
            problems.append('exit code %d, expected 2' % proc.returncode)
        if proc.stdout.strip():
            problems.append('stdout not empty: ' + proc.stdout[:200])
        after = snapshot(tmp)
        if os.path.exists(out_path) or after != before:
            problems.append('wrote output: ' + ', '.join(sorted(k for k in set(before) | set(after)
                                                                 if before.get(k) != after.get(k))))
        lines = [l for l in proc.stderr.splitlines() if excerpt.replace('<tmp>', tmp) in l]
        if not lines:
            problems.append('stderr lacks %r:\n%s' % (excerpt, proc.stderr))
        message = lines[0] if lines else proc.stderr.strip().splitlines()[0] if proc.stderr.strip() else ''
        message = message.replace(tmp, '<tmp>').replace(SOURCE, '<src>')
        message = REGISTRY_LISTING.sub(r'\1<registered names>', message)
        if len(message) > 220:
            message = message[:217] + '...'
        shown = ' '.join(['--out <tmp>/out'] if binary in EXPERIMENTS_WITH_OUT_DIR and '--out' not in args else [])
        shown = (shown + ' ' + ' '.join(a.replace('@SCENARIO@', '<scenario>').replace('@TMP@', '<tmp>')
                                        for a in args)).strip()
        row = '| %s | `%s` | `%s` | %d | `%s` |' % (cls, binary, shown.replace('|', '\\|'), proc.returncode,
                                                   message.replace('|', '\\|').replace('`', "'"))
        return row, problems


# A registry's list of valid names is shown as <registered names>, so that
# registering a solver, integrator or controller leaves the table unchanged
# (the binaries still print the whole list; the cases' excerpts check its start).
REGISTRY_LISTING = re.compile(r'(unknown (?:riccati solver|integrator|controller) "[^"]*"'
                              r'(?: \(did you mean "[^"]*"\?\))?; valid choices: )[a-z0-9, -]*[a-z0-9]')

HEADER = """# Bad input: every class tried, and what it gets

Generated by `tests/bad_input/bad_input_table.py` (ctest `bad_input_table`
runs every case and fails if this file differs from what the binaries answer;
regenerate with `python3 tests/bad_input/bad_input_table.py --bin build/<preset>/bin
--write tests/BAD_INPUT.md`). Each case requires exit code 2, the quoted message
on stderr, nothing on stdout and nothing written (neither `--out` nor any other
file). Scenario cases edit `experiments/scenarios/regulation.json` (cobra:
adds the key); matrix cases replace one file of the scalar problem a = b = q =
r = 1. Campaign cases (`monte_carlo`) edit `experiments/campaigns/standard.json`;
cases "after ..." first run a tiny campaign for real (flown with `pd`, 0.05 s)
to have a journal or a shard to resume or merge, and nothing below `<tmp>`
may change after that. `<tmp>` is a fresh temporary directory, `<scenario>`
the edited scenario or campaign. `<registered names>` stands for the list of
every registered solver, integrator or controller name, which the binaries print.

| class of bad input | binary | arguments | exit | message (excerpt: the line naming the problem) |
| --- | --- | --- | --- | --- |
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--bin', required=True, help='directory of the built binaries')
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument('--check', help='the committed table to compare with')
    mode.add_argument('--write', help='write the table here')
    a = parser.parse_args()
    rows, failures = [], []
    for cls, binary, args, files, scenario, excerpt, setup in CASES:
        if not os.path.exists(os.path.join(a.bin, binary)):
            failures.append('%s: binary %s not built' % (cls, binary))
            continue
        row, problems = run_case(a.bin, cls, binary, args, files, scenario, excerpt, setup)
        rows.append(row)
        for p in problems:
            failures.append('%s (%s %s): %s' % (cls, binary, ' '.join(args), p))
    table = HEADER + '\n'.join(rows) + '\n\n%d cases.\n' % len(rows)
    if a.write:
        with open(a.write, 'w') as f:
            f.write(table)
    else:
        with open(a.check) as f:
            committed = f.read()
        if committed != table:
            import difflib
            sys.stdout.writelines(difflib.unified_diff(committed.splitlines(True), table.splitlines(True),
                                                       a.check, 'this run'))
            failures.append('%s differs from what the binaries answer; regenerate it with: python3 %s --bin %s '
                            '--write %s' % (a.check, os.path.relpath(__file__), a.bin, a.check))
    for f in failures:
        print('FAIL: ' + f)
    print('%d cases, %d failures' % (len(rows), len(failures)))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
