package net.geneticreanimation.gui.editor;

import java.util.ArrayList;
import java.util.List;
import java.util.function.BooleanSupplier;
import net.geneticreanimation.creature.Animal;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.sim.Arena;
import net.geneticreanimation.sim.Trial;

/**
 * "Try it": a body dropped under gravity in the run's arena and physics, with no brain, every
 * joint's drive holding the command it starts with (a rest angle of 0, the muscles' rest
 * lengths) at every step, to see whether it stands before evolving it. Each step is checked as
 * a {@link Trial}'s is (the sane bound and the sane speed, {@link Trial#SANE_SPEED_PX_PER_S});
 * the first step that breaks them ends it. The same physics as evaluation, so the same result
 * every time. Not thread-safe: one call runs on one thread (never the Event Dispatch Thread).
 */
public final class TryOut {
    /** How long a body is dropped for, seconds of simulated time. */
    public static final double SECONDS = 4;
    /** A pose is kept every this many steps, to play the drop back. */
    public static final int POSE_EVERY = 2;

    /**
     * What happened.
     *
     * @param steps       steps simulated (fewer than asked if a step broke the checks)
     * @param seconds     the time they took in the arena, s
     * @param startHeight the tracked part's centre above the ground's top at the start, px
     * @param endHeight   the same at the end, px
     * @param lowest      its lowest over the drop, px
     * @param brokeAt     the step that broke the sane-speed (or bound) rule, or −1 if none did
     * @param fastest     the highest speed any part reached between two steps, px/s
     * @param poses       every {@link #POSE_EVERY}th pose, the first at the start
     */
    public record Result(int steps, double seconds, double startHeight, double endHeight, double lowest, int brokeAt,
                         double fastest, List<Pose> poses) {
        public Result {
            poses = List.copyOf(poses);
        }

        public boolean broke() {
            return brokeAt >= 0;
        }
    }

    private TryOut() {
    }

    /**
     * Drops the body of {@code config} for {@link #SECONDS}; stops early, with what it has, when
     * {@code cancelled} says so (asked every 50 steps).
     */
    public static Result drop(RunConfig config, BooleanSupplier cancelled) {
        BodyDefinition body = config.blueprint().body();
        Arena arena = new Arena(config.physics());
        Animal animal = arena.addAnimal(config.blueprint().evolvingBody(false));
        double timeStep = config.physics().timeStep();
        int steps = (int) Math.round(SECONDS / timeStep);
        double start = height(animal, body);
        double lowest = start;
        double fastest = 0;
        int brokeAt = -1;
        List<Pose> poses = new ArrayList<>();
        poses.add(animal.pose());
        double[] lastX = new double[body.partCount()];
        double[] lastY = new double[body.partCount()];
        remember(animal, lastX, lastY);
        int taken = 0;
        while (taken < steps && !(taken % 50 == 0 && cancelled.getAsBoolean())) {
            arena.step();
            taken++;
            for (int i = 0; i < body.partCount(); i++) {
                fastest = Math.max(fastest, Math.hypot(animal.xPx(i) - lastX[i], animal.yPx(i) - lastY[i]) / timeStep);
            }
            remember(animal, lastX, lastY);
            if (!animal.isSound(Trial.boundPx(config.physics(), taken), Trial.SANE_SPEED_PX_PER_S)) {
                brokeAt = taken;
                break;
            }
            lowest = Math.min(lowest, height(animal, body));
            for (int output = 0; output < animal.outputs(); output++) {
                animal.holdCommand(output, animal.command(output));
            }
            if (taken % POSE_EVERY == 0) {
                poses.add(animal.pose());
            }
        }
        return new Result(taken, taken * timeStep, start, height(animal, body), lowest, brokeAt, fastest, poses);
    }

    private static void remember(Animal animal, double[] x, double[] y) {
        for (int i = 0; i < x.length; i++) {
            x[i] = animal.xPx(i);
            y[i] = animal.yPx(i);
        }
    }

    /** The tracked part's centre above the ground's top, px (y grows downwards). */
    private static double height(Animal animal, BodyDefinition body) {
        return BodyDefinition.GROUND_TOP_Y_PX - animal.yPx(body.tracked());
    }
}
