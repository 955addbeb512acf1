package net.geneticreanimation.gui.editor;

import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingValues;

/**
 * The run a body from the editor evolves in: the window's settings with that body, written
 * whole as {@code run.properties} keeps a body ({@code body=NAME: part ...; track ...}), checked
 * as every run's settings are (the original's joint on light parts among them). Thread-safe.
 */
public final class BodyRun {
    /** Where a problem of the body's settings is said to come from. */
    public static final String ORIGIN = "body editor";

    private BodyRun() {
    }

    /** {@code base} with {@code body} (and the worm's segment count, which another body needs). */
    public static RunConfig config(RunConfig base, BodyDefinition body) throws InvalidSettingException {
        SettingValues values = base.toSettingValues("settings")
                .with(Setting.BODY, Setting.BODY.type().format(body), ORIGIN)
                .with(Setting.SEGMENTS, Integer.toString(body.isWorm() ? body.partCount()
                        : BodyDefinition.WORM.partCount()), ORIGIN);
        return RunConfig.from(values);
    }
}
