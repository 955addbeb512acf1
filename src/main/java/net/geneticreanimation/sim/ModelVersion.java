package net.geneticreanimation.sim;

import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.base.Parameter;
import net.geneticreanimation.creature.PixelScale;
import org.jbox2d.common.Settings;

/**
 * What the program computes from a run's settings, beyond the settings themselves. A run folder
 * records its model version, so that it replays and resumes exactly as it ran: model 1 folders
 * keep model 1 forever. A new version is added (never an old one changed) whenever the same
 * settings would give other results. Immutable and thread-safe.
 */
public enum ModelVersion implements Keyed {
    /**
     * Every box keeps jbox2d's own skin of {@link Settings#polygonRadius} (0.01 m, 0.5 px at the
     * default scale), so touching segments cannot fold flat. Every run before model versions
     * were recorded, and every {@code run.properties} without one.
     */
    V1(1, Double.NaN),
    /**
     * Every box (segments, ground, wall) has a skin of 0.01 px, so that touching boxes rest
     * against each other as the original engine's did and a gap folds flat; chosen by measuring
     * evolution against the 2009 program's (docs/model.md, "The skin").
     */
    V2(2, 0.01),
    /**
     * Model 2, except that the {@code jump} task measures the body's lowest point from the step
     * it has settled on the ground ({@link Task#JUMP}), so that the start's drop is never a jump
     * (docs/model.md, "Tasks").
     */
    V3(3, 0.01);

    /** The model new runs get. */
    public static final ModelVersion NEWEST = V3;

    /** The {@code model} setting: what the simulation computes beyond the settings. */
    public static final Parameter MODEL = Parameter.typed("model", ModelVersion.NEWEST.key(), "VERSION",
            "What the program computes from the settings below, "
            + "beyond them: 3 (model 2, but task jump counts once the body has settled on the ground), "
            + "2 (every box with a skin of 0.01 px, so that parts rest against each other and a "
            + "gap folds flat, as in the original engine) or 1 (jbox2d's own skin of 0.01 m, 0.5 px: every run "
            + "before model 2). A run replays and resumes with the model it was made with. See docs/model.md.");

    private final int number;
    private final double skinPx;

    ModelVersion(int number, double skinPx) {
        this.number = number;
        this.skinPx = skinPx;
    }

    /** The number a settings file records, for example {@code 2}. */
    public int number() {
        return number;
    }

    /** The key of this version in settings files: its number. */
    @Override
    public String key() {
        return Integer.toString(number);
    }

    /**
     * Whether {@code jump} scores the lowest corner once the body has settled (model 3 on), not,
     * as models 1 and 2 do, the lowest part centre after a fixed {@link Task#JUMP_SETTLING_STEPS}.
     */
    public boolean jumpsFromRest() {
        return number >= 3;
    }

    /** The skin of every box at {@code scale}, metres. */
    public float skinMetres(PixelScale scale) {
        return this == V1 ? Settings.polygonRadius : scale.length(skinPx);
    }
}
