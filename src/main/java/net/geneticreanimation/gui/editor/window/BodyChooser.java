package net.geneticreanimation.gui.editor.window;

import java.awt.Component;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.filechooser.FileNameExtensionFilter;

/** The file dialogs for body files: one to open, one to save as (a name without {@code .body} gets it). EDT only. */
public final class BodyChooser {
    private BodyChooser() {
    }

    /** A body file chosen to open, or empty if none was. */
    public static Optional<Path> toOpen(Component parent, String title) {
        JFileChooser chooser = chooser(title);
        return chooser.showOpenDialog(parent) == JFileChooser.APPROVE_OPTION
                ? Optional.of(chooser.getSelectedFile().toPath()) : Optional.empty();
    }

    /** A file to save a body as, {@code current} (its file so far) replaced without asking, any other file only if the user says so. */
    static Optional<Path> toSave(Component parent, Optional<Path> current) {
        JFileChooser chooser = chooser("Save body");
        if (chooser.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) {
            return Optional.empty();
        }
        Path chosen = chooser.getSelectedFile().toPath();
        if (!chosen.getFileName().toString().endsWith(".body")) {
            chosen = chosen.resolveSibling(chosen.getFileName() + ".body");
        }
        if (Files.exists(chosen) && !chosen.equals(current.orElse(null))
                && JOptionPane.showConfirmDialog(parent, chosen + " exists. Replace it?", "Replace the file?",
                JOptionPane.OK_CANCEL_OPTION) != JOptionPane.OK_OPTION) {
            return Optional.empty();
        }
        return Optional.of(chosen);
    }

    private static JFileChooser chooser(String title) {
        JFileChooser chooser = new JFileChooser(Path.of("").toAbsolutePath().toFile());
        chooser.setFileFilter(new FileNameExtensionFilter("Body files (*.body)", "body"));
        chooser.setDialogTitle(title);
        return chooser;
    }
}
