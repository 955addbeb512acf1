package net.geneticreanimation.gui;

import java.awt.Component;
import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.function.UnaryOperator;
import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.filechooser.FileNameExtensionFilter;
import net.geneticreanimation.io.Installation;

/**
 * The window's dialogs: choosing files and folders, problems, notes and questions. A file to
 * save is never replaced without asking, together with any companion file it writes (a
 * genome's settings). Opening starts in the folder last opened from (the runs folder at
 * first); saving always in the runs folder. Messages are wrapped to a readable width, so a long path never makes a
 * dialog as wide as the screen. Confined to the Event Dispatch Thread.
 */
final class FileDialogs {
    /** Characters per line of a dialog's message. */
    static final int LINE_CHARS = 80;

    private final Component parent;
    /** At first the folder new runs go under, where a run to open most likely is; else the working folder. */
    private File lastFolder = runsFolder();

    /** The folder new runs go under, if it exists, else the working folder: where files to save are offered. */
    static File runsFolder() {
        return (Files.isDirectory(Installation.current().runs()) ? Installation.current().runs()
                : Path.of("")).toAbsolutePath().toFile();
    }

    FileDialogs(Component parent) {
        this.parent = parent;
    }

    Optional<Path> open(String title, FileNameExtensionFilter filter) {
        JFileChooser chooser = new JFileChooser(lastFolder);
        chooser.setDialogTitle(title);
        chooser.setFileFilter(filter);
        return answer(chooser, chooser.showOpenDialog(parent));
    }

    Optional<Path> folder(String title) {
        JFileChooser chooser = new JFileChooser(lastFolder);
        chooser.setDialogTitle(title);
        chooser.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        chooser.setApproveButtonText("Open");
        return answer(chooser, chooser.showOpenDialog(parent));
    }

    /**
     * Asks where to save, adding {@code extension} to a name without it; if the file, or the
     * {@code companion} it brings (null: none), exists, asks whether to replace it, and on no
     * lets the user choose again.
     */
    Optional<Path> save(String title, FileNameExtensionFilter filter, String extension, UnaryOperator<Path> companion) {
        return save(title, filter, extension, companion, null, null);
    }

    /**
     * As {@link #save(String, FileNameExtensionFilter, String, UnaryOperator)}, the name {@code
     * suggested} filled in (null: none) and {@code options} beside the files (null: none).
     */
    Optional<Path> save(String title, FileNameExtensionFilter filter, String extension, UnaryOperator<Path> companion,
                        String suggested, javax.swing.JComponent options) {
        // Files to save are offered in the runs folder, never in the folder something was last opened from.
        JFileChooser chooser = new JFileChooser(runsFolder()) {
            @Override
            public void approveSelection() {
                Path file = withExtension(getSelectedFile().toPath(), extension);
                List<Path> existing = new ArrayList<>();
                for (Path written : companion == null ? List.of(file) : List.of(file, companion.apply(file))) {
                    if (Files.exists(written)) {
                        existing.add(written);
                    }
                }
                if (existing.isEmpty() || confirm("Replace?", replaceQuestion(existing), "Replace", "Cancel")) {
                    setSelectedFile(file.toFile());
                    super.approveSelection();
                }
            }
        };
        chooser.setDialogTitle(title);
        chooser.setFileFilter(filter);
        if (suggested != null) {
            chooser.setSelectedFile(chooser.getCurrentDirectory().toPath().resolve(suggested).toFile());
        }
        if (options != null) {
            chooser.setAccessory(options);
        }
        return answer(chooser, chooser.showSaveDialog(parent));
    }

    private static String replaceQuestion(List<Path> existing) {
        StringBuilder text = new StringBuilder(existing.size() == 1 ? "This file exists:\n" : "These files exist:\n");
        existing.forEach(file -> text.append(file).append('\n'));
        return text.append("\nReplace ").append(existing.size() == 1 ? "it" : "them").append('?').toString();
    }

    private Optional<Path> answer(JFileChooser chooser, int answer) {
        if (answer != JFileChooser.APPROVE_OPTION || chooser.getSelectedFile() == null) {
            return Optional.empty();
        }
        lastFolder = chooser.getCurrentDirectory();
        return Optional.of(chooser.getSelectedFile().toPath());
    }

    static Path withExtension(Path file, String extension) {
        String name = file.getFileName().toString();
        return name.toLowerCase(Locale.ROOT).endsWith(extension) ? file : file.resolveSibling(name + extension);
    }

    void problem(String title, String message) {
        JOptionPane.showMessageDialog(parent, wrap(message), title, JOptionPane.ERROR_MESSAGE);
    }

    void note(String title, String message) {
        JOptionPane.showMessageDialog(parent, wrap(message), title, JOptionPane.INFORMATION_MESSAGE);
    }

    /** Asks a yes-or-no question whose default answer is no. */
    boolean confirm(String title, String question, String yes, String no) {
        Object[] options = {yes, no};
        return JOptionPane.showOptionDialog(parent, wrap(question), title, JOptionPane.YES_NO_OPTION,
                JOptionPane.QUESTION_MESSAGE, null, options, options[1]) == 0;
    }

    /** {@code text} broken into lines of at most {@link #LINE_CHARS} characters where it has spaces. */
    static String wrap(String text) {
        StringBuilder out = new StringBuilder();
        for (String paragraph : text.split("\n", -1)) {
            int lineStart = out.length();
            for (String word : paragraph.split(" ")) {
                if (out.length() - lineStart + word.length() > LINE_CHARS && out.length() > lineStart) {
                    out.setLength(out.length() - 1);
                    out.append('\n');
                    lineStart = out.length();
                }
                out.append(word).append(' ');
            }
            if (out.length() > 0 && out.charAt(out.length() - 1) == ' ') {
                out.setLength(out.length() - 1);
            }
            out.append('\n');
        }
        return out.substring(0, Math.max(0, out.length() - 1));
    }
}
