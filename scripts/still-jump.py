# Task jump on a still body (docs/results.md, "The tasks study"): each shipped body with a brain
# whose weights are all 0, so that it outputs nothing, scored by model 2 and model 3; and from
# model 3's trace where its lowest point's drop onto the ground ends (its last step more than
# 2 px up before it first rests), the most steps in a row it was within 2 px before that, and the
# step model 3 starts counting (30 steps in a row within 2 px).
# Usage: python3 scripts/still-jump.py JAR   (every number comes from `replay --headless --trace`)
import csv, math, os, re, subprocess, sys, tempfile

jar = sys.argv[1]
GROUND_PX, REST_PX, REST_STEPS = 190.0, 2.0, 30
BODIES = ('worm', 'snake-12', 'quadruped', 'biped', 'starfish')


def gr(*args):
    return subprocess.run(['java', '-jar', jar, *args], capture_output=True, text=True, check=True).stdout


def parts(body):
    with open(os.path.join('config', 'bodies', body + '.body')) as f:
        return [(line.split()[1], float(line.split()[2]), float(line.split()[3])) for line in f if line.startswith('part ')]


print('| body | drop ends (step) | longest rest before it (steps) | model 3 counts from (step) | still score, model 2 | model 3 |')
print('| --- | --- | --- | --- | --- | --- |')
with tempfile.TemporaryDirectory() as tmp:
    for body in BODIES:
        probe = os.path.join(tmp, body + '-probe')
        gr('evolve', '--body', body, '--generations', '1', '--population', '2', '--lifespan', '1', '--out', probe)
        length = int(open(os.path.join(probe, 'best-0.txt')).read().split('\n')[4])
        genome = os.path.join(tmp, body + '.txt')
        with open(genome, 'w') as f:
            f.write('#   populationeSize\n#   genotypeSize\n# * fitness genotype\n1\n%d\n0 %s\n'
                    % (length, ' '.join(['0'] * length)))
        scores, trace = {}, os.path.join(tmp, body + '.csv')
        for model in ('2', '3'):
            config = os.path.join(tmp, body + '-' + model + '.properties')
            with open(config, 'w') as f:
                f.write('body=%s\ntask=jump\nmodel=%s\n' % (body, model))
            out = gr('replay', genome, '--headless', '--config', config, *(['--trace', trace] if model == '3' else []))
            scores[model] = float(re.search(r'recomputed fitness: (\S+)', out).group(1))
        sizes, lowest = parts(body), []
        with open(trace) as f:
            for row in csv.DictReader(f):  # columns y_NAME, angle_NAME; the built-in worm's y0, angle0
                key = lambda what, i, name: row.get(f'{what}_{name}', row.get(f'{what}{i}'))
                lowest.append(min(GROUND_PX - float(key('y', i, n)) - w / 2 * abs(math.sin(float(key('angle', i, n))))
                                  - h / 2 * abs(math.cos(float(key('angle', i, n)))) for i, (n, w, h) in enumerate(sizes)))
        run, counts = 0, None
        for step, clearance in enumerate(lowest, 1):
            run = run + 1 if clearance <= REST_PX else 0
            if run == REST_STEPS:
                counts = step
                break
        ends = max((s for s, c in enumerate(lowest[:counts], 1) if c > REST_PX), default=0)
        longest = run = 0
        for clearance in lowest[:ends]:
            run = run + 1 if clearance <= REST_PX else 0
            longest = max(longest, run)
        print(f'| {body} | {ends} | {longest} | {counts + 1} | {scores["2"]:.2f} px | {scores["3"]:.2f} px |')
