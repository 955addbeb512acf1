package net.geneticreanimation.gui;

import java.awt.Component;
import java.awt.event.KeyEvent;
import java.util.ArrayList;
import java.util.List;
import javax.swing.Action;
import javax.swing.KeyStroke;

/**
 * The Help menu's actions: every key the window answers to (listed from the actions
 * themselves, so it is never out of date), the model in short, where the documentation is,
 * and the version. Confined to the Event Dispatch Thread.
 */
final class HelpMenu {
    /** The model in a few lines; docs/model.md says it all. */
    static final String MODEL = "An animal of boxes joined at their gaps moves along the ground: by default the"
            + " original's worm of segments, or another body (the setting body: a shipped one, a body file of your"
            + " own, docs/bodies.md; with evolve-body each genome also shapes its own body). Its brain is a"
            + " Hopfield-style net, every node connected to every node, whose first nodes receive the senses"
            + " (by default each joint's height) and set each joint's drive (for a servo, the target angle: node"
            + " value times pi). A genome is the net's weights. Each generation, every animal lives for the life"
            + " span (4000 steps of 1/60 s by default) and its fitness is how far its tracked part (the worm's"
            + " front segment) travelled, in the original's pixels. The genetic algorithm keeps the elite, then breeds the rest by tournament selection,"
            + " crossover and mutation. The same seed gives the same run, bit for bit, on any number of threads.";
    /** The documentation's files, relative to the program's folder. */
    static final List<String> DOCS = List.of("README.md: what the program does, the commands",
            "docs/gui.md: this window, its views, files and keys", "docs/model.md: the animal, brain, world and GA",
            "docs/experiments.md: plot, experiments and their reports",
            "docs/results.md: what was measured: against the original, the gaits, the studies",
            "docs/reliability.md: what is guaranteed and how it is tested",
            "docs/performance.md: speed, and how it is measured",
            "docs/bodies.md: the shipped animals and body files of your own",
            "docs/evolving-bodies.md: evolving the body with the brain",
            "docs/install.md: installing, and where runs and examples go");
    /** What the pointer does, which no menu shows. */
    static final List<String> POINTER = List.of("Mouse wheel over the world: zoom in / out",
            "Drag the world: move the view off the animal (F follows it again)",
            "Click a generation in the list or the chart: replay its best",
            "Click an animal in the whole generation: replay it",
            "Point at a brain node: its role and value, its joint ringed in the world",
            "Point at a matrix cell: its weight j->i",
            "Drag the seek bar: show any step simulated so far");

    private HelpMenu() {
    }

    /** The menu's actions; {@code shortcuts} are the window's actions whose keys the first lists. */
    static List<Action> actions(Component parent, List<Action> shortcuts, String version) {
        FileDialogs dialogs = new FileDialogs(parent);
        return List.of(
                Shortcuts.action("About", null, e -> About.show(parent, version),
                        "The version, where the examples are and where new runs go"),
                Shortcuts.action("Keys", KeyStroke.getKeyStroke(KeyEvent.VK_F1, 0),
                        e -> dialogs.note("Keys", keys(shortcuts) + "\n\nThe pointer:\n" + String.join("\n", POINTER)),
                        "Every key and mouse gesture the window answers to (F1)"),
                Shortcuts.action("The model in short", null, e -> dialogs.note("The model in short", MODEL)),
                Shortcuts.action("Documentation", null, e -> dialogs.note("Documentation",
                        "The documentation is in the program's folder:\n" + String.join("\n", DOCS))));
    }

    /** One line per action with a key: its keys, then what it does, e.g. "F5: Start". */
    static String keys(List<Action> actions) {
        List<String> lines = new ArrayList<>();
        for (Action action : actions) {
            if (action == null || !(action.getValue(Action.ACCELERATOR_KEY) instanceof KeyStroke key)) {
                continue;
            }
            StringBuilder line = new StringBuilder(text(key));
            if (action.getValue(Shortcuts.OTHER_KEYS) instanceof KeyStroke[] others) {
                for (KeyStroke other : others) {
                    line.append(", ").append(text(other));
                }
            }
            lines.add(line + ": " + String.valueOf(action.getValue(Action.NAME)).replace("...", ""));
        }
        return String.join("\n", lines);
    }

    /** E.g. "Ctrl+Shift+R", "F5", "NumPad +". */
    static String text(KeyStroke key) {
        String modifiers = java.awt.event.InputEvent.getModifiersExText(key.getModifiers());
        String name = KeyEvent.getKeyText(key.getKeyCode());
        return modifiers.isEmpty() ? name : modifiers + "+" + name;
    }
}
