# The tasks study's tables (docs/results.md, config/tasks.properties): per arm the final bests'
# fitness in the task's unit and their gaits (T1-T3), the climbers that gained a step, the
# followers' held-out score on follow-seed 1001-1020 (T4; also for [worm-follow-varied], whose targets
# were drawn anew each generation: own score on generation 49's targets), and T5: [worm-distance] against
# [worm-distance-per-energy] on the final bests' distance (Mann-Whitney U, Vargha-Delaney A).
# Usage: python3 scripts/tasks-study.py JAR DIR [--seeds A-B] [--body worm|quadruped] [--held-out]
#        (needs Python 3 with scipy; every number comes from `replay --headless --all --csv`)
import csv, os, re, subprocess, sys, statistics as st, tempfile
from scipy.stats import mannwhitneyu
from studystats import iqr, vargha_delaney_a as A

args = sys.argv[1:]
seeds = None
held_out = '--held-out' in args
if held_out:
    args.remove('--held-out')
if '--seeds' in args:
    i = args.index('--seeds'); a, b = args[i + 1].split('-'); seeds = range(int(a), int(b) + 1)
    del args[i:i + 2]
bodies = ('worm', 'quadruped')
if '--body' in args:
    i = args.index('--body'); bodies = (args[i + 1],); del args[i:i + 2]
jar, out = args[0], args[1]
STEP_PX = 8.0
FOLLOWS = ('-follow', '-follow-varied')


def replay(files, *extra):
    fd, path = tempfile.mkstemp(suffix='.csv'); os.close(fd); os.remove(path)
    rows = []
    for f in files:  # one file at a time: replay --all reads one population or genome file
        subprocess.run(['java', '-jar', jar, 'replay', f, '--headless', '--all', '--csv', path, *extra],
                       check=True, stdout=subprocess.DEVNULL)
        with open(path) as h:
            rows.extend(csv.DictReader(h))
        os.remove(path)
    return rows


def bests(arm):
    folder = os.path.join(out, arm)
    if not os.path.isdir(folder):
        return []
    found = sorted(int(d[5:]) for d in os.listdir(folder) if d.startswith('seed-'))
    return [os.path.join(folder, f'seed-{s}', 'best-49.txt') for s in found
            if (seeds is None or s in seeds) and os.path.exists(os.path.join(folder, f'seed-{s}', 'best-49.txt'))]


def gaits(rows):
    names = ['rolling', 'hop-rolling', 'walking', 'hopping', 'peristaltic', 'leaping', 'crawling', 'twitching', 'failed']
    counts = {g: sum(1 for r in rows if r['gait'] == g) for g in names}
    return ', '.join(f'{g} {n}' for g, n in counts.items() if n)


arms = [a for body in bodies
        for a in (f'{body}-distance', f'{body}-jump', f'{body}-climb', f'{body}-follow', f'{body}-follow-varied',
                   f'{body}-distance-per-energy')]
print('| arm | runs | final best, median (IQR) | work per px, median | gaits of the final bests |')
print('| --- | --- | --- | --- | --- |')
own = {}
for arm in arms:
    files = bests(arm)
    if not files:
        continue
    rows = replay(files)
    own[arm] = rows
    distance_rows = replay(files, '--task', 'distance')
    per_px = [float(r['work_px']) / float(r['fitness']) for r in distance_rows if float(r['fitness']) > 0]
    print(f"| {arm} | {len(rows)} | {iqr([float(r['fitness']) for r in rows])} | "
          f"{st.median(per_px) if per_px else float('nan'):.0f} | {gaits(rows)} |")
    if arm.endswith('-climb'):
        gained = sum(1 for r in rows if float(r['fitness']) >= STEP_PX)
        print(f"T3 {arm}: {gained} of {len(rows)} end at least one step ({STEP_PX:.0f} px) higher")
    if arm.endswith(FOLLOWS):
        sides = []  # (left reached, left targets, right reached, right targets) per final best
        for f in files:
            text = subprocess.run(['java', '-jar', jar, 'replay', f, '--headless'], capture_output=True,
                                  text=True, check=True).stdout
            m = re.search(r'left (\d+) of (\d+) .*right (\d+) of (\d+)', text)
            sides.append(tuple(int(g) for g in m.groups()))
        both = sum(1 for s in sides if s[0] > 0 and s[2] > 0)
        print(f"T4 {arm}: targets reached, all bests together: left {sum(s[0] for s in sides)} of "
              f"{sum(s[1] for s in sides)}, right {sum(s[2] for s in sides)} of {sum(s[3] for s in sides)}; "
              f"bests reaching targets on both sides: {both} of {len(sides)}")
    if arm.endswith(FOLLOWS) and held_out:
        scores = {}
        for s in range(1001, 1021):
            for r in replay(files, '--task', 'follow', '--follow-seed', str(s)):
                scores.setdefault(r['file'], []).append(float(r['fitness']))
        kept = [(st.mean(scores[r['file']]), float(r['fitness'])) for r in rows]
        print(f"T4 {arm}: own {iqr([k[1] for k in kept])} px/s, held-out (follow-seed 1001-1020) "
              f"{iqr([k[0] for k in kept])} px/s")
for body in bodies:
    d, e = f'{body}-distance', f'{body}-distance-per-energy'
    if d in own and e in own:
        x = [float(r['fitness']) for r in replay(bests(d), '--task', 'distance')]
        ey = replay(bests(e), '--task', 'distance')
        y = [float(r['fitness']) for r in ey]
        p = mannwhitneyu(y, x, alternative='two-sided').pvalue
        print(f"T5 {body}: distance of the final bests, {d} {iqr(x)} px, {e} {iqr(y)} px; "
              f"U-test p={p:.4f}, A({e} > {d})={A(y, x):.2f}; rolling {sum(r['gait'] == 'rolling' for r in own[d])}/{len(x)}"
              f" against {sum(r['gait'] == 'rolling' for r in ey)}/{len(y)}")
