package net.geneticreanimation.gui;

import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import javax.swing.Action;
import javax.swing.KeyStroke;
import net.geneticreanimation.gui.editor.BodyDraft;
import net.geneticreanimation.gui.editor.BodyText;
import net.geneticreanimation.gui.editor.window.BodyChooser;
import net.geneticreanimation.gui.editor.window.EditorWindow;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;

/**
 * The Body menu: a new body, or a body file, in the body editor ({@link EditorWindow}), whose
 * Try it and Evolve this body use this window's settings, and whose Evolve starts the run here.
 * Confined to the Event Dispatch Thread.
 */
final class BodyMenu {
    private final MainWindow window;
    private final SettingsPanel settings;
    private final ViewerModel model;

    BodyMenu(MainWindow window, SettingsPanel settings, ViewerModel model) {
        this.window = window;
        this.settings = settings;
        this.model = model;
    }

    List<Action> actions() {
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        return List.of(
                Shortcuts.action("New body", KeyStroke.getKeyStroke(KeyEvent.VK_B, ctrl),
                        e -> edit(BodyDraft.empty("body"), Optional.empty()),
                        "Draw a body of your own in the body editor (Ctrl+B)"),
                Shortcuts.action("Edit body...", KeyStroke.getKeyStroke(KeyEvent.VK_B, ctrl | InputEvent.SHIFT_DOWN_MASK),
                        e -> chooseAndEdit(), "Open a body file in the body editor (Ctrl+Shift+B)"));
    }

    /** Opens the editor on {@code draft}, from {@code file} if any. */
    EditorWindow edit(BodyDraft draft, Optional<Path> file) {
        EditorWindow editor = new EditorWindow(draft, file, host());
        editor.open();
        return editor;
    }

    private void chooseAndEdit() {
        Optional<Path> file = BodyChooser.toOpen(window, "Edit body");
        if (file.isPresent()) {
            try {
                edit(BodyText.open(file.get()), file);
            } catch (InputFileException e) {
                new FileDialogs(window).problem("Cannot open the body", e.getMessage());
            }
        }
    }

    /** The editor's view of this window: the settings in its fields, and a run started here. */
    private EditorWindow.Host host() {
        return new EditorWindow.Host() {
            @Override
            public RunConfig settings() throws InvalidSettingException {
                return settings.config();
            }

            @Override
            public void evolve(RunConfig config) {
                if (model.busy()) {
                    new FileDialogs(window).problem("Cannot evolve the body", "A run is in progress here: stop it"
                            + " first (Shift+F5), then Evolve this body again.");
                    return;
                }
                int threads;
                try {
                    threads = settings.threads();
                } catch (InvalidSettingException e) {
                    new FileDialogs(window).problem("Cannot evolve the body", e.getMessage());
                    return;
                }
                settings.show(config, threads);
                window.toFront();
                window.startEvolving();
            }
        };
    }
}
