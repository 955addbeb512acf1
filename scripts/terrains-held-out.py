# The worlds study's held-out test (docs/results.md): reads the CSVs of replay --all --terrain on each
# held-out terrain (DIR/hills-*.csv), prints each arm's held-out score and share kept, and the planned tests.
# Usage: python3 scripts/terrains-held-out.py DIR FIRST-SEED LAST-SEED   (needs Python 3 with scipy)
import csv, glob, re, sys, statistics as st
from scipy.stats import mannwhitneyu
from studystats import holm, quartiles as q, vargha_delaney_a as A
out = sys.argv[1]
runs = {}  # (arm, seed) -> list of held-out fitness
own = {}
for f in sorted(glob.glob(out + '/hills-*.csv')):
    for row in csv.DictReader(open(f)):
        m = re.search(r'terrains/([^/]+)/seed-(\d+)/best-49.txt', row['file'])
        key = (m.group(1), int(m.group(2)))
        runs.setdefault(key, []).append(float(row['fitness']))
        own[key] = float(row['recorded_fitness'])
def arm(name, seeds):
    return {s: st.mean(runs[(name, s)]) for (a, s) in runs if a == name and s in seeds}
seeds = set(range(int(sys.argv[2]), int(sys.argv[3]) + 1))
for name in sorted({a for (a, s) in runs}):
    h = arm(name, seeds)
    if not h: continue
    o = {s: own[(name, s)] for s in h}
    shares = [h[s]/o[s] for s in h if o[s] > 0]
    print(f"{name}: n={len(h)} own median {q(list(o.values()))[0]:.1f} held-out median {q(list(h.values()))[0]:.1f} (IQR {q(list(h.values()))[1]:.1f}..{q(list(h.values()))[2]:.1f}); share kept median {q(shares)[0]:.2f} (IQR {q(shares)[1]:.2f}..{q(shares)[2]:.2f}, runs with own>0: {len(shares)})")
tests = []
for (a, b, label) in [('hills', 'hills-varies', 'Q2'), ('flat', 'hills', 'Q2b')]:
    x = list(arm(a, seeds).values()); y = list(arm(b, seeds).values())
    if len(x) and len(y):
        p = mannwhitneyu(y, x, alternative='two-sided').pvalue
        tests.append((label, a, b, p, A(y, x), len(x), len(y)))
adj = holm({t[0]: t[3] for t in tests})
for t in tests:
    print(f"{t[0]}: {t[2]} vs {t[1]} (n {t[6]}, {t[5]}): U-test p={t[3]:.4f}, Holm p={adj[t[0]]:.4f}, A({t[2]} > {t[1]})={t[4]:.2f}")
