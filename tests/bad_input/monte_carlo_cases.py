"""The bad-input cases of monte_carlo: every flag, --resume and merge
misuse, and every key of experiments/campaigns/standard.json (missing, unknown,
wrong type, non-finite, out of range). Added to bad_input_table.py's table."""
import json
import os
import re


def add(case, edited, STANDARD, REGULATION):
    """Adds the cases through case(...) (bad_input_table.case); edited() makes scenario or campaign files."""
    S = '@SCENARIO@'
    # ---- monte_carlo: flags ----
    MC = 'monte_carlo'
    case('unknown flag', MC, ['--no-such-flag'], 'The following argument was not expected: --no-such-flag')
    case('flag without its value', MC, ['--runs'], '--runs: 1 required INT:INT in [1 - 100000000] missing')
    for value, excerpt in [('0', 'Value 0 not in range 1 to 100000000'), ('-3', 'Value -3 not in range'),
                           ('200000000', 'Value 200000000 not in range 1 to 100000000'),
                           ('many', 'Value many not in range'), ('1.5', 'Value 1.5 not in range')]:
        case('--runs out of range or not an integer', MC, ['--runs', value], '--runs: ' + excerpt)
    for value in ['0', '-1', 'nan', 'inf']:
        case('--tf not a finite number > 0', MC, ['--tf', value], '--tf: must be a finite number >= 1e-09, got ' + value)
    case('--tf so long the scenario has too many steps', MC, ['--tf', '1e9'],
         '/tf_s: tf_s * control_rate_hz = 1e+12 control steps')
    for value, excerpt in [('0', 'Value 0 not in range 1 to 4096'), ('100000', 'Value 100000 not in range 1 to 4096'),
                           ('two', 'Value two not in range')]:
        case('--threads zero, huge or not a number', MC, ['--threads', value], '--threads: ' + excerpt)
    for value in ['0', 'nan']:
        case('--progress-interval not a finite number > 0', MC, ['--progress-interval', value],
             '--progress-interval: must be a finite number >= 0.001, got ' + value)
    for value in ['2/2', '3/2', '1', '-1/3', '1/0', 'a/b', '1/2/3', '1/2x', '']:
        case('--shard not K/N with 0 <= K < N', MC, ['--shard', value],
             '--shard: "%s" is not K/N with 0 <= K < N' % value)
    case('--replay case outside the campaign', MC, ['--replay', '1000'], '--replay: case 1000 is outside [0, 1000)')
    case('--replay case outside the campaign', MC, ['--runs', '6', '--replay', '6'], '--replay: case 6 is outside [0, 6)')
    case('--replay negative', MC, ['--replay', '-1'], '--replay: must be a case index >= 0, got -1')
    case('--replay with --resume or --shard', MC, ['--replay', '1', '--resume'], '--replay runs one case: no --resume, no --shard')
    case('--replay with --resume or --shard', MC, ['--replay', '1', '--shard', '0/2'],
         '--replay runs one case: no --resume, no --shard')
    case('unknown controller name (flag)', MC, ['--controller', 'lqr'],
         '--controller: unknown controller "lqr"; valid choices: pd, sddre, sdre, smc')
    case('unknown solver name (flag)', MC, ['--controller', 'sddre/euler'],
         '--controller sddre/euler: unknown riccati solver "euler"; valid choices: backward-cvode')
    case('unknown solver name (flag)', MC, ['--controller', 'sddre/'], '--controller sddre/: unknown riccati solver ""')
    case('controller given twice (flag)', MC, ['--controller', 'pd', '--controller', 'pd'], '--controller pd: given twice')
    case('unknown solver option (flag)', MC, ['--solver-option', 'max_step_s=1e-3'],
         '/solver_options: solver option max_step_s=1e-3: riccati solver "lyapunov-negative" has no option "max_step_s"')
    case('solver option without a value (flag)', MC, ['--solver-option', 'max_step_s'],
         '--solver-option: solver option "max_step_s": expected KEY=VALUE')
    case('solver option for a campaign without SDDRE (flag)', MC, ['--controller', 'pd', '--solver-option', 'care_method=schur'],
         '/solver_options: the campaign flies no sddre/<solver> to take solver options')
    case('--out is an existing file', MC, ['--out', '@TMP@/a_file'], 'exists and is not a directory', files={'a_file': 'x\n'})
    case('--out empty', MC, ['--out', ''], '--out: must not be empty')
    case('--out below an existing file', MC, ['--out', '@TMP@/a_file/sub'], 'a_file is not a directory',
         files={'a_file': 'x\n'})

    # ---- monte_carlo: --resume ----
    # A tiny campaign flown for real: 2 cases (one per shard with --shard K/2) with pd, 0.05 s.
    def tiny(out, *extra, runs=2):
        return ['--runs', str(runs), '--quick', '--tf', '0.05', '--no-plots', '--controller', 'pd'] + list(extra) + [
            '--out', '@TMP@/' + out]


    def edited_runs(part, edit):
        """A file maker: part's runs.csv after edit(list of lines)."""
        def make(tmp):
            with open(os.path.join(tmp, part, 'runs.csv')) as f:
                lines = f.read().splitlines(True)
            return ''.join(edit(lines))
        return make


    case('--resume a journal of another campaign (after a 2-run campaign)', MC, tiny('prev', '--resume', runs=3),
         'prev/campaign.json is another campaign than this one', setup=[tiny('prev')])
    case('--resume a journal without its campaign.json', MC, tiny('prev', '--resume'),
         'prev/runs.csv has no <tmp>/prev/campaign.json beside it', files={'prev/runs.csv': 'case\n'})
    case('--resume a journal that is not a runs.csv (after a 2-run campaign)', MC, tiny('prev', '--resume'),
         'prev/runs.csv: line 1 is not the runs.csv header', setup=[tiny('prev')],
         files={'prev/runs.csv': 'case,controller\n'})
    case('--resume a journal with a garbled line (after a 2-run campaign)', MC, tiny('prev', '--resume'),
         'prev/runs.csv: line 2 is not a run record', setup=[tiny('prev')],
         files={'prev/runs.csv': edited_runs('prev', lambda l: l[:1] + ['0,pd,oops\n'] + l[1:])})
    case('--resume a journal holding a run twice (after a 2-run campaign)', MC, tiny('prev', '--resume'),
         'holds case 1 with controller pd twice', setup=[tiny('prev')],
         files={'prev/runs.csv': edited_runs('prev', lambda l: l + l[-1:])})
    case('--resume a journal holding a case outside the campaign (after a 2-run campaign)', MC, tiny('prev', '--resume'),
         'holds case 7, outside [0, 2) of campaign standard', setup=[tiny('prev')],
         files={'prev/runs.csv': edited_runs('prev', lambda l: l[:1] + ['7' + l[1][1:]])})
    case('--resume a journal holding an unknown controller (after a 2-run campaign)', MC, tiny('prev', '--resume'),
         'holds a run of controller "lqr", which campaign standard does not fly', setup=[tiny('prev')],
         files={'prev/runs.csv': edited_runs('prev', lambda l: l[:1] + [l[1].replace(',pd,', ',lqr,')])})
    case('--resume a journal of another shard (after shard 0/2)', MC, tiny('prev', '--shard', '1/2', '--resume'),
         'prev/runs.csv holds case 0, which is not in shard 1/2 of 2 runs', setup=[tiny('prev', '--shard', '0/2')])

    # ---- monte_carlo merge ----
    case('merge: unknown flag', MC, ['merge', '--no-such-flag', '@TMP@'], 'The following argument was not expected')
    case('merge: no part', MC, ['merge'], 'parts is required')
    case('merge: part missing', MC, ['merge', '@TMP@/none'], 'Path does not exist: <tmp>/none')
    case('merge: part without campaign.json', MC, ['merge', '@TMP@/empty'],
         'merge: <tmp>/empty: no campaign.json in <tmp>/empty (not the --out directory of a monte_carlo run?)',
         files={'empty/runs.csv': 'case\n'})
    case('merge: parts of different campaigns (after two campaigns)', MC, ['merge', '@TMP@/p0', '@TMP@/q1'],
         'q1/campaign.json is another campaign than <tmp>/p0/campaign.json',
         setup=[tiny('p0', '--shard', '0/2'), tiny('q1', '--shard', '1/2', runs=3)])
    case('merge: overlapping shards (after shards 0/2, 1/2)', MC, ['merge', '@TMP@/p0', '@TMP@/p1', '@TMP@/p0'],
         'case 0 with controller pd is in both <tmp>/p0 and <tmp>/p0 (overlapping shards?)',
         setup=[tiny('p0', '--shard', '0/2'), tiny('p1', '--shard', '1/2')])
    case('merge: a shard missing (after shard 0/2)', MC, ['merge', '@TMP@/p0'],
         '1 of 2 runs missing, the first case 1 with controller pd (a shard missing or unfinished?); --partial',
         setup=[tiny('p0', '--shard', '0/2')])
    case('merge: a truncated runs.csv (after shard 0/2)', MC, ['merge', '@TMP@/p0'], 'p0/runs.csv: line 2 is truncated',
         setup=[tiny('p0', '--shard', '0/2')], files={'p0/runs.csv': edited_runs('p0', lambda l: l[:1] + [l[1][:9]])})
    case('merge: a part holding a case outside the campaign (after shard 0/2)', MC, ['merge', '@TMP@/p0'],
         'merge: <tmp>/p0 holds case 9, outside [0, 2)', setup=[tiny('p0', '--shard', '0/2')],
         files={'p0/runs.csv': edited_runs('p0', lambda l: l[:1] + ['9' + l[1][1:]])})

    # ---- monte_carlo: campaign files ----
    C = ['--campaign', S]


    def campaign(*pairs, delete=()):
        return edited(pairs, delete, base=STANDARD)


    case('campaign file missing', MC, ['--campaign', '@TMP@/none.json'], 'campaign <tmp>/none.json: cannot be read')
    case('campaign file name empty', MC, ['--campaign', ''], 'campaign : cannot be read')
    case('campaign file is a directory', MC, ['--campaign', '@TMP@'], 'campaign <tmp>: is a directory')
    case('campaign file empty', MC, C, 'not valid JSON', scenario=edited(text=''))
    case('campaign not JSON (truncated)', MC, C, 'not valid JSON: [json.exception.parse_error',
         scenario=edited(text='{"name": "x", "runs": '))
    case('campaign not an object', MC, C, '/: must be an object, got array', scenario=edited(text='[1]'))
    for key in ['name', 'seed', 'runs', 'scenario', 'controllers', 'sddre_solvers', 'success_radius_m', 'envelope',
                'initial_state', 'model_mismatch', 'wind_gust', 'measurement_noise']:
        case('missing key', MC, C, '/%s: missing key' % key, scenario=campaign(delete=[key]))
    case('missing key', MC, C, '/envelope/ground_z_m: missing key', scenario=campaign(delete=['envelope/ground_z_m']))
    case('unknown key (typo)', MC, C, '/seeds: unknown key', scenario=campaign(('seeds', 1)))
    case('unknown key (typo)', MC, C, '/wind_gust/peak_force: unknown key', scenario=campaign(('wind_gust/peak_force', 1)))
    case('wrong type', MC, C, '/name: must be a string, got number', scenario=campaign(('name', 3)))
    case('wrong type', MC, C, '/runs: must be an integer', scenario=campaign(('runs', '10')))
    case('wrong type', MC, C, '/envelope: must be an object, got number', scenario=campaign(('envelope', 1)))
    case('wrong type', MC, C, '/controllers: must be a non-empty array of strings', scenario=campaign(('controllers', 'pd')))
    case('wrong type', MC, C, '/scenario: must be a string', scenario=campaign(('scenario', 5)))
    case('wrong type', MC, C, '/solver_options: must be an object', scenario=campaign(('solver_options', 3)))
    case('wrong type', MC, C, '/solver_options/care_method: must be a number or a string',
         scenario=campaign(('solver_options', {'care_method': [1]})))
    case('wrong array length', MC, C, '/initial_state/position_offset_m: must have 3 entries, got 2',
         scenario=campaign(('initial_state/position_offset_m', [1, 1])))
    case('wrong array length', MC, C, '/wind_gust/start_s: must have 2 entries, got 3',
         scenario=campaign(('wind_gust/start_s', [0, 1, 2])))
    for key in ['success_radius_m', 'mass_fraction', 'position_m', 'ground_z_m']:
        case('non-finite number (overflowing literal)', MC, C, 'key "%s", number 1e999: must be finite' % key,
             scenario=lambda key=key: re.sub(r'"%s": [-0-9.e]+' % key, '"%s": 1e999' % key, campaign()()))
    for value, excerpt in [(-1, '/seed: must be in [0, '), (1.5, '/seed: must be an integer')]:
        case('seed negative or fractional', MC, C, excerpt, scenario=campaign(('seed', value)))
    for value, excerpt in [(0, '/runs: must be in [1, 100000000], got 0'), (-5, '/runs: must be in [1, 100000000], got -5'),
                           (200000000, '/runs: must be <= 100000000, got 200000000'), (1.5, '/runs: must be an integer')]:
        case('run count zero, negative, too many or fractional', MC, C, excerpt, scenario=campaign(('runs', value)))
    case('scenario file missing', MC, C, '/scenario: scenario file "no_such.json" found neither beside',
         scenario=campaign(('scenario', 'no_such.json')))
    case('inline scenario with a bad key', MC, C, '(key /scenario): /tf_s: must be > 0, got -1',
         scenario=lambda: campaign()().replace('"regulation.json"', json.dumps(
             dict(json.load(open(REGULATION)), tf_s=-1))))
    case('empty name list', MC, C, '/controllers: must be a non-empty array of strings', scenario=campaign(('controllers', [])))
    case('empty name list', MC, C, '/sddre_solvers: must be a non-empty array of strings',
         scenario=campaign(('sddre_solvers', [])))
    case('unknown controller name (campaign)', MC, C, '/controllers/0: unknown controller "lqr"; valid choices: pd, sddre',
         scenario=campaign(('controllers/0', 'lqr')))
    case('controller listed twice (campaign)', MC, C, '/controllers: "pd" is listed twice',
         scenario=campaign(('controllers', ['pd', 'pd'])))
    case('unknown solver name (campaign)', MC, C, '/sddre_solvers/1: unknown riccati solver "euler"; valid choices:',
         scenario=campaign(('sddre_solvers/1', 'euler')))
    for key, value, excerpt in [
            ('success_radius_m', 0, 'must be > 0, got 0'), ('success_radius_m', -0.5, 'must be > 0, got -0.5'),
            ('max_consecutive_solver_failures', -1, 'must be in [0, '),
            ('max_consecutive_solver_failures', 2.5, 'must be an integer'),
            ('envelope/max_position_radius_m', 0, 'must be > 0, got 0'),
            ('envelope/max_speed_m_per_s', -1, 'must be > 0, got -1'),
            ('envelope/max_body_rate_rad_per_s', None, 'must be a number, got null'),
            ('initial_state/velocity_m_per_s/1', -1, 'must be >= 0, got -1'),
            ('model_mismatch/mass_fraction', 1.5, 'must be in [0, 0.90000000000000002], got 1.5'),
            ('model_mismatch/mass_fraction', 1.0, 'must be in [0, 0.90000000000000002], got 1'),
            ('model_mismatch/inertia_fraction', -0.1, 'must be in [0, 0.90000000000000002], got -0.10000000000000001'),
            ('actuator_limits/max_thrust_to_weight', 0, 'must be > 0, got 0'),
            ('actuator_limits/max_thrust_to_weight', -2, 'must be > 0, got -2'),
            ('actuator_limits/max_torque_nm/1', 0, 'must be > 0, got 0'),
            ('wind_gust/peak_force_n/0', -1, 'must be >= 0, got -1'),
            ('wind_gust/duration_s/0', 0, 'must be > 0'),
            ('measurement_noise/position_m', -0.01, 'must be >= 0, got -0.01'),
            ('measurement_noise/body_rate_rad_per_s', '0.01', 'must be a number, got string'),
    ]:
        case('out of range or wrong type: ' + key, MC, C, '/%s: %s' % (key, excerpt), scenario=campaign((key, value)))
    case('out of range: an upper bound below its lower bound', MC, C, '/wind_gust/start_s/1: must be >= the lower bound 8, got 0',
         scenario=campaign(('wind_gust/start_s', [8, 0])))
    case('unknown attitude distribution', MC, C,
         '/initial_state/attitude: unknown attitude distribution "upside-down"; valid choices: scenario, uniform-so3',
         scenario=campaign(('initial_state/attitude', 'upside-down')))
    case('unknown key (typo)', MC, C, '/actuator_limits/max_thrust: unknown key',
         scenario=campaign(('actuator_limits/max_thrust', 2.0)))
