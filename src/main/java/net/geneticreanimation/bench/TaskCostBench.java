package net.geneticreanimation.bench;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.SensedBody;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.sim.Task;
import net.geneticreanimation.sim.Trial;

/**
 * What each task's fitness costs against the evaluation it is part of, measured in one run: for
 * each task, the same genomes evaluated (one thread, whole lives), and the task's tally alone fed
 * the very bodies those lives went through, recorded step by step and played back to it in a
 * tight loop (less the cost of the playback without a tally). The tally's time per step over
 * the evaluation's is the task's share of an evaluation. Not thread-safe.
 */
public final class TaskCostBench {
    /** How many times the recorded lives are played back to a tally per round: enough to time nanoseconds. */
    static final int PLAYBACKS = 20;

    private TaskCostBench() {
    }

    /** One task's settings: the task, and the world it runs in (climb's rises). */
    public record Setup(Task task, PhysicsSettings physics) {
    }

    /**
     * One task's figures, medians over the rounds.
     *
     * @param evaluationNanosPerStep a whole evaluation's time per step simulated
     * @param tallyNanosPerStep      the task's tally's time per step
     */
    public record Row(Task task, Spread evaluationNanosPerStep, Spread tallyNanosPerStep) {
        /** The tally's share of an evaluation's time. */
        public double share() {
            return tallyNanosPerStep.median() / evaluationNanosPerStep.median();
        }
    }

    public static List<Row> measure(List<Setup> setups, Blueprint blueprint, int lifespan, List<Genome> genomes,
                                    int warmups, int repetitions) {
        List<Row> rows = new ArrayList<>();
        for (Setup setup : setups) {
            List<Recorded> lives = new ArrayList<>();
            for (Genome genome : genomes) {
                lives.add(Recorded.of(genome, setup.physics(), blueprint, lifespan));
            }
            double[] evaluation = new double[repetitions];
            double[] tally = new double[repetitions];
            for (int round = -warmups; round < repetitions; round++) {
                long steps = 0;
                long start = System.nanoTime();
                for (Genome genome : genomes) {
                    Trial trial = new Trial(genome, setup.physics(), blueprint);
                    trial.advance(lifespan);
                    steps += trial.steps();
                    sink += trial.score().fitness();
                }
                long evaluated = System.nanoTime() - start;
                long played = 0;
                long withTally = 0;
                long without = 0;
                for (int k = 0; k < PLAYBACKS; k++) {
                    for (Recorded life : lives) {
                        withTally += life.playBack(setup.task(), setup.physics(), true);
                        without += life.playBack(setup.task(), setup.physics(), false);
                        played += life.steps();
                    }
                }
                if (round >= 0) {
                    evaluation[round] = (double) evaluated / Math.max(1, steps);
                    tally[round] = Math.max(0, (double) (withTally - without) / Math.max(1, played));
                }
            }
            rows.add(new Row(setup.task(), Spread.of(evaluation), Spread.of(tally)));
        }
        return List.copyOf(rows);
    }

    /** The table: one line per task. */
    public static List<String> table(List<Row> rows) {
        List<String> lines = new ArrayList<>();
        lines.add(String.format(Locale.ROOT, "%-20s %16s %14s %18s", "task", "evaluation ns/step", "tally ns/step",
                "tally / evaluation"));
        for (Row row : rows) {
            lines.add(String.format(Locale.ROOT, "%-20s %16.0f %14.1f %17.3f%%", row.task().key(),
                    row.evaluationNanosPerStep().median(), row.tallyNanosPerStep().median(), 100 * row.share()));
        }
        return lines;
    }

    /** key=value lines: {@code task.jump.tally_over_evaluation=0.0004} and the times with their spreads. */
    public static Map<String, String> keyValues(List<Row> rows) {
        Map<String, String> values = new LinkedHashMap<>();
        for (Row row : rows) {
            String key = "task." + row.task().key() + ".";
            values.put(key + "evaluation_ns_per_step", spread(row.evaluationNanosPerStep(), 0));
            values.put(key + "tally_ns_per_step", spread(row.tallyNanosPerStep(), 2));
            values.put(key + "tally_over_evaluation", String.format(Locale.ROOT, "%.5f", row.share()));
        }
        return values;
    }

    private static String spread(Spread s, int decimals) {
        String f = "%." + decimals + "f";
        return String.format(Locale.ROOT, f + " (min " + f + ", max " + f + ")", s.median(), s.min(), s.max());
    }

    /** Kept so the JIT cannot drop what is timed. */
    private static double sink;

    /** One life's bodies, step by step, as a {@link SensedBody} that can be moved to any step. */
    static final class Recorded implements SensedBody {
        private final int parts;
        private final int tracked;
        private final double[] x;
        private final double[] y;
        private final double[] depth;
        private final double[] work;
        private final Terrain ground;
        private int at;

        private Recorded(int parts, int tracked, double[] x, double[] y, double[] depth, double[] work, Terrain ground) {
            this.parts = parts;
            this.tracked = tracked;
            this.x = x;
            this.y = y;
            this.depth = depth;
            this.work = work;
            this.ground = ground;
        }

        static Recorded of(Genome genome, PhysicsSettings physics, Blueprint blueprint, int lifespan) {
            Trial trial = new Trial(genome, physics, blueprint);
            SensedBody body = trial.body();
            int parts = body.parts();
            List<double[]> xs = new ArrayList<>();
            List<double[]> ys = new ArrayList<>();
            List<double[]> depths = new ArrayList<>();
            List<Double> works = new ArrayList<>();
            do {
                double[] px = new double[parts];
                double[] py = new double[parts];
                double[] pd = new double[parts];
                for (int i = 0; i < parts; i++) {
                    px[i] = body.xPx(i);
                    py[i] = body.yPx(i);
                    pd[i] = body.depthBelowCentrePx(i);
                }
                xs.add(px);
                ys.add(py);
                depths.add(pd);
                works.add(trial.workPx());
            } while (trial.steps() < lifespan && trial.advance(1) == 1);
            int steps = xs.size();
            double[] x = new double[steps * parts];
            double[] y = new double[steps * parts];
            double[] depth = new double[steps * parts];
            double[] work = new double[steps];
            for (int s = 0; s < steps; s++) {
                System.arraycopy(xs.get(s), 0, x, s * parts, parts);
                System.arraycopy(ys.get(s), 0, y, s * parts, parts);
                System.arraycopy(depths.get(s), 0, depth, s * parts, parts);
                work[s] = works.get(s);
            }
            return new Recorded(parts, body.tracked(), x, y, depth, work, physics.habitat().terrain());
        }

        /** Steps after the start. */
        int steps() {
            return work.length - 1;
        }

        /** Plays the life back, to a fresh tally of {@code task} or to none; returns the nanoseconds taken. */
        long playBack(Task task, PhysicsSettings physics, boolean toTally) {
            long start = System.nanoTime();
            at = 0;
            Task.Tally tally = toTally ? task.start(this, physics) : null;
            double sum = 0;
            for (int s = 1; s < work.length; s++) {
                at = s;
                sum += x[at * parts + tracked];
                if (tally != null) {
                    tally.step(this);
                    sum += tally.targetXPx();
                }
            }
            if (tally != null) {
                sum += tally.fitness(this, work[work.length - 1]);
            }
            sink += sum;
            return System.nanoTime() - start;
        }

        /** The fitness a fresh tally of {@code task} gives the life played back: the life's own, if nothing is lost. */
        double fitness(Task task, PhysicsSettings physics) {
            at = 0;
            Task.Tally tally = task.start(this, physics);
            for (int s = 1; s < work.length; s++) {
                at = s;
                tally.step(this);
            }
            return tally.fitness(this, work[work.length - 1]);
        }

        @Override
        public int parts() {
            return parts;
        }

        @Override
        public double xPx(int i) {
            return x[at * parts + i];
        }

        @Override
        public double yPx(int i) {
            return y[at * parts + i];
        }

        @Override
        public double angle(int i) {
            return 0;
        }

        @Override
        public double depthBelowCentrePx(int i) {
            return depth[at * parts + i];
        }

        @Override
        public boolean touchesGround(int i) {
            return false;
        }

        @Override
        public double groundYPx(double xPx) {
            return ground.groundYPx(xPx);
        }

        @Override
        public int tracked() {
            return tracked;
        }
    }
}
