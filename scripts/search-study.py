# The search study's tables (docs/results.md, config/search.properties): S1 the final best per arm
# against the baseline arm (Mann-Whitney U, Holm, Vargha-Delaney A), S2 evaluations to 116 px,
# S3 distinct gaits among each run's five fittest of its last generation (of a MAP-Elites run: the
# five fittest elites of its final archive, and the gaits among all its elites), S4 MAP-Elites'
# coverage and QD-score at the end.
# Usage: python3 scripts/search-study.py JAR DIR BASELINE-ARM ARM [ARM ...] [--seeds A-B]
#        (needs Python 3 with scipy; the gaits come from `replay --headless --all --check --csv`)
import csv, os, subprocess, sys, statistics as st, tempfile
from scipy.stats import mannwhitneyu
from studystats import holm, iqr, vargha_delaney_a as A

TARGET_PX = 116.0
args = sys.argv[1:]
seeds = None
if '--seeds' in args:
    i = args.index('--seeds'); a, b = args[i + 1].split('-'); seeds = range(int(a), int(b) + 1)
    del args[i:i + 2]
jar, out, arms = args[0], args[1], args[2:]


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def runs(arm):
    folder = os.path.join(out, arm)
    found = sorted(int(d[5:]) for d in os.listdir(folder) if d.startswith('seed-'))
    return [s for s in found if seeds is None or s in seeds
            if os.path.exists(os.path.join(folder, f'seed-{s}', 'stats.csv'))]


def population(folder):
    with open(os.path.join(folder, 'run.properties')) as f:
        for line in f:
            if line.startswith('population'):
                return int(line.split('=')[1])
    return 10


def last_generation_file(folder):
    stats = rows(os.path.join(folder, 'stats.csv'))
    g = int(stats[-1]['generation'])
    archive = os.path.join(folder, f'archive-{g}.txt')  # MAP-Elites' (novelty's archive holds behaviours)
    if os.path.exists(archive) and 'format=map-elites' in open(archive).read(400):
        return archive
    return os.path.join(folder, f'generation-{g}.txt')


def gaits(path):
    """The gaits of the file's five fittest by recorded fitness, and of all its lives (None if not replayed)."""
    with tempfile.NamedTemporaryFile(suffix='.csv', delete=False) as tmp:
        csv_path = tmp.name
    os.remove(csv_path)
    done = subprocess.run(['java', '-jar', jar, 'replay', path, '--headless', '--all', '--check', '--csv', csv_path],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode == 1:
        print(f'{path}: not replayed exactly: {done.stdout.strip().splitlines()[-1]}', file=sys.stderr)
    if not os.path.exists(csv_path):  # a program that cannot replay this file: no gaits
        print(f'{path}: {done.stderr.strip()}', file=sys.stderr)
        return None, None
    individuals = rows(csv_path)
    os.remove(csv_path)
    fittest = sorted(individuals, key=lambda r: -float(r['recorded_fitness']))[:5]
    return [r['gait'] for r in fittest], [r['gait'] for r in individuals]


def measure(arm):
    result = {}
    for s in runs(arm):
        folder = os.path.join(out, arm, f'seed-{s}')
        stats = rows(os.path.join(folder, 'stats.csv'))
        n = population(folder)
        best = max(float(r['max']) for r in stats)
        reach = next((int(r['generation']) for r in stats if float(r['max']) >= TARGET_PX), None)
        last = stats[-1]
        last_file = last_generation_file(folder)
        top, every = gaits(last_file)
        result[s] = dict(best=best, evals=None if reach is None else (reach + 1) * n,
                         gaits=None if top is None else len(set(top)),
                         archive=os.path.basename(last_file).startswith('archive-'), every=every,
                         coverage=last.get('coverage'), qd=last.get('qd_score'))
    return result


data = {arm: measure(arm) for arm in arms}
base = data[arms[0]]
print('| arm | runs | final best, median (IQR) px | evaluations to 116 px, median (runs reaching) |'
      ' distinct gaits in top 5, median | coverage | QD-score |')
print('| --- | --- | --- | --- | --- | --- | --- |')
for arm in arms:
    d = data[arm]
    reached = [v['evals'] for v in d.values() if v['evals'] is not None]
    cov = [float(v['coverage']) for v in d.values() if v['coverage']]
    qd = [float(v['qd']) for v in d.values() if v['qd']]
    print(f"| {arm} | {len(d)} | {iqr([v['best'] for v in d.values()])} | "
          f"{st.median(reached) if reached else '-'} ({len(reached)}/{len(d)}) | "
          f"{st.median(g) if (g := [v['gaits'] for v in d.values() if v['gaits'] is not None]) else '-'} | "
          f"{f'{st.median(cov):.3f}' if cov else '-'} | {f'{st.median(qd):.0f}' if qd else '-'} |")
tests = []
for arm in arms[1:]:
    x = [v['best'] for v in base.values()]; y = [v['best'] for v in data[arm].values()]
    tests.append((arm, mannwhitneyu(y, x, alternative='two-sided').pvalue, A(y, x)))
adjusted = holm({arm: p for arm, p, a in tests})
for arm, p, a in tests:
    print(f"S1 {arm} vs {arms[0]}: U-test p={p:.4f}, Holm p={adjusted[arm]:.4f}, A({arm} > {arms[0]})={a:.2f}")
for arm in arms:  # a MAP-Elites arm: the gaits its final maps hold
    maps = {s: v for s, v in data[arm].items() if v['archive'] and v['every'] is not None}
    if not maps:
        continue
    top = [v['gaits'] for v in maps.values()]
    every = [len(set(v['every'])) for v in maps.values()]
    print(f"S3 {arm}: distinct gaits among the five fittest elites of the final map, median {st.median(top)}"
          f" ({min(top)}..{max(top)}; runs with 1, 2, 3+: {sum(g == 1 for g in top)}, {sum(g == 2 for g in top)},"
          f" {sum(g >= 3 for g in top)}); among all its elites, median {st.median(every)} ({min(every)}..{max(every)})")
    s = max(maps, key=lambda s: maps[s]['best'])
    counts = {g: maps[s]['every'].count(g) for g in sorted(set(maps[s]['every']), key=maps[s]['every'].index)}
    print(f"S3 {arm}: the best run, seed {s} ({maps[s]['best']:.1f} px), holds {len(counts)} gaits among its"
          f" {len(maps[s]['every'])} elites: " + ', '.join(f'{g} {c}' for g, c in counts.items()))
