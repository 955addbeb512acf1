package net.geneticreanimation.gui;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;

/**
 * Which of the window's settings apply to a body, and the words for those that do not: the
 * settings panel disables a field that does not apply and shows why, and labels the
 * population with the body's plural. No Swing; stateless.
 */
final class BodyRules {
    private BodyRules() {
    }

    /** Why {@code setting} does not apply to {@code body}, or empty if it does. */
    static Optional<String> whyNot(Setting<?> setting, BodyDefinition body) {
        if (setting == Setting.SEGMENTS && !body.isWorm()) {
            return Optional.of("segments applies to the worm alone; the " + body.name() + " takes its "
                    + body.partCount() + " parts from its body file");
        }
        if (setting == Setting.JOINT && body.jointCount() > 0 && ownDrives(body).size() == body.jointCount()) {
            return Optional.of("every joint of the " + body.name() + " names its own drive in its body file ("
                    + String.join(", ", driveNames(body)) + "), so joint changes nothing");
        }
        return Optional.empty();
    }

    /** The drives the joints of {@code body} name, in order, each once ("servo", "muscle"). */
    static List<String> driveNames(BodyDefinition body) {
        Set<String> names = new LinkedHashSet<>();
        for (JointKind kind : ownDrives(body)) {
            names.add(kind.key());
        }
        return List.copyOf(names);
    }

    /** What the joint field shows for a body whose joints all name their drive: "servo (the body's own)". */
    static String ownDrivesShown(BodyDefinition body) {
        return String.join(", ", driveNames(body)) + " (the body's own)";
    }

    private static List<JointKind> ownDrives(BodyDefinition body) {
        List<JointKind> drives = new ArrayList<>();
        for (int j = 0; j < body.jointCount(); j++) {
            body.joint(j).drive().ifPresent(drives::add);
        }
        return drives;
    }

    /** The population's label for {@code body}: "population (worms)", "population (animals)". */
    static String populationLabel(BodyDefinition body) {
        return "population (" + body.plural() + ")";
    }

    /**
     * The settings of {@code config} the window has no field for whose values differ from the
     * built-in defaults, as "key=value" ("setae=10"): carried into the next run, so they are
     * said.
     */
    static List<String> carriedUnseen(RunConfig config) {
        Map<Setting<?>, String> values = config.toValues();
        Map<Setting<?>, String> defaults = RunConfig.defaults().toValues();
        List<String> carried = new ArrayList<>();
        for (Setting<?> setting : Setting.values()) {
            if (!setting.inWindow() && values.containsKey(setting)
                    && !values.get(setting).equals(defaults.get(setting))) {
                carried.add(setting.key() + "=" + values.get(setting));
            }
        }
        return carried;
    }
}
