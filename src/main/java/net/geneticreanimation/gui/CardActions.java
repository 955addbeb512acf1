package net.geneticreanimation.gui;

import java.awt.Window;
import java.awt.datatransfer.DataFlavor;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import javax.swing.Action;
import javax.swing.JComponent;
import javax.swing.JTextField;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.TransferHandler;
import javax.swing.filechooser.FileNameExtensionFilter;
import net.geneticreanimation.io.CreatureCard;
import net.geneticreanimation.io.Installation;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * The window's creature cards (docs/cards.md): File &gt; Export creature writes the replayed
 * individual as a card, into the user's cards folder unless another is chosen; File &gt; Gallery
 * shows the shipped recordings and those cards; a card dropped on the window, or opened, is
 * replayed. A card that cannot be read gets a dialog naming its file, line and problem, and
 * changes nothing.
 *
 * <p>Confined to the Event Dispatch Thread, apart from the gallery's reading thread.
 */
final class CardActions {
    static final FileNameExtensionFilter CARDS = new FileNameExtensionFilter("Creature cards (*.creature)",
            CreatureCard.EXTENSION.substring(1));

    /** Where the gallery looks: the shipped recordings (if found) and the user's cards folder, where cards are saved. */
    record Shelves(Optional<Path> recordings, Path cards) {
        static Shelves of(Installation installation) {
            return new Shelves(installation.examples().map(folder -> folder.resolve("recordings")),
                    installation.cards());
        }
    }

    private final ViewerModel model;
    private final Window parent;
    private final FileDialogs dialogs;
    private final String version;
    private Shelves shelves;
    private final ExecutorService background = Executors.newSingleThreadExecutor(task -> {
        Thread thread = new Thread(task, "gallery-worker");
        thread.setDaemon(true);
        return thread;
    });
    private final Action export;
    private final Action gallery;
    private Gallery shown;

    CardActions(ViewerModel model, Window parent, String version, Shelves shelves) {
        this.model = model;
        this.parent = parent;
        this.dialogs = new FileDialogs(parent);
        this.version = version;
        this.shelves = shelves;
        export = Shortcuts.action("Export creature...", KeyStroke.getKeyStroke(KeyEvent.VK_E,
                InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK), e -> exportReplayed(),
                "Save the replayed individual as a creature card, one file that replays exactly anywhere (Ctrl+Shift+E)");
        gallery = Shortcuts.action("Gallery...", KeyStroke.getKeyStroke(KeyEvent.VK_G,
                InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK), e -> showGallery(),
                "The shipped recordings and your creature cards; click one to replay it (Ctrl+Shift+G)");
        model.addListener(new ModelListener() {
            @Override
            public void replayedChanged() {
                export.setEnabled(model.replayed() != null);
            }
        });
        export.setEnabled(model.replayed() != null);
    }

    /** The File menu's card entries, in order. */
    List<Action> menu() {
        return List.of(export, gallery);
    }

    /** Where the gallery looks and cards are saved (for a window not of the installation's, as tests open). */
    void useShelves(Shelves other) {
        shelves = other;
    }

    Shelves shelves() {
        return shelves;
    }

    /** The gallery open now, or null. */
    Gallery gallery() {
        return shown != null && shown.isDisplayable() ? shown : null;
    }

    /** Replays the card {@code file}, or says why it cannot be read. */
    void openCard(Path file) {
        try {
            replay(CreatureCard.read(file), file);
        } catch (InputFileException e) {
            dialogs.problem("Cannot open", Problems.forPerson(e));
        } catch (InvalidSettingException e) {
            dialogs.problem("Cannot open", e.getMessage());
        }
    }

    private void replay(CreatureCard card, Path file) {
        SavedGenome saved = card.saved(file);
        model.openGenome(Replayable.of(saved), "Replaying the card " + card.name() + " (" + file
                + ", its own settings). Press F5 to evolve with these settings.");
    }

    private void replay(GalleryEntry entry) {
        model.openGenome(Replayable.of(entry.saved()), "Replaying " + entry.name() + " from the gallery ("
                + entry.saved().file() + "). Press F5 to evolve with these settings.");
    }

    private void showGallery() {
        if (gallery() != null) {
            shown.toFront();
            return;
        }
        shown = new Gallery(parent, shelves.recordings(), shelves.cards(), background, this::replay);
        shown.setVisible(true);
    }

    /** Asks for a name, a note and where (the cards folder at first), then writes the replayed individual's card. */
    private void exportReplayed() {
        Replayable replayed = model.replayed();
        if (replayed == null) {
            return;
        }
        double fitness = replayed.recordedFitness();
        if (Double.isNaN(fitness)) {
            // A genome saved without its fitness: the card records the replay's own, once it has ended.
            ReplayTrack track = model.player().track();
            if (track == null || !track.complete()) {
                dialogs.note("Not yet", "the genome has no recorded fitness and its replay is still being simulated;"
                        + " export it once the replay has ended");
                return;
            }
            fitness = track.finalScore().fitness();
        }
        JTextField name = new JTextField(replayed.caption(), 16);
        name.setName("card name");
        JTextField note = new JTextField("", 16);
        note.setName("card note");
        javax.swing.JPanel options = new javax.swing.JPanel(new java.awt.GridLayout(0, 1, 0, 2));
        options.setBorder(javax.swing.BorderFactory.createTitledBorder("Card"));
        options.add(new javax.swing.JLabel("Name"));
        options.add(name);
        options.add(new javax.swing.JLabel("Note"));
        options.add(note);
        javax.swing.JPanel top = new javax.swing.JPanel(new java.awt.BorderLayout());
        top.add(options, java.awt.BorderLayout.NORTH);
        try {
            Files.createDirectories(shelves.cards());
        } catch (IOException e) {
            // The chooser then starts where it can; the user chooses another folder.
        }
        // An absolute name also opens the chooser in its folder: the cards folder.
        Optional<Path> chosen = dialogs.save("Export the creature", CARDS, CreatureCard.EXTENSION, null,
                shelves.cards().toAbsolutePath().resolve(fileName(replayed.caption())).toString(), top);
        if (chosen.isEmpty()) {
            return;
        }
        String why = Optional.ofNullable(CreatureCard.whyNotName(name.getText()))
                .orElse(CreatureCard.whyNotNote(note.getText()));
        if (why != null) {
            dialogs.problem("Cannot export", why);
            return;
        }
        Path file = chosen.get();
        try {
            OutputFiles.check("", file, List.of());
            new CreatureCard(name.getText(), note.getText(), replayed.config(), replayed.genome(), fitness)
                    .write(file, version);
            model.setMessage("Saved the card " + file + ".");
            if (gallery() != null) {
                // The gallery open shows the card just saved.
                shown.dispose();
                showGallery();
            }
        } catch (OutputFiles.Refused e) {
            dialogs.problem("Cannot export", e.getMessage());
        } catch (IOException e) {
            dialogs.problem("Cannot export", file + ": " + e.getMessage());
        }
    }

    /** A file name for a card called {@code name}: its letters, digits, dots, dashes and underscores. */
    static String fileName(String name) {
        String plain = name.replaceAll("[^A-Za-z0-9._-]+", "-").replaceAll("^-+|-+$", "");
        return (plain.isEmpty() ? "creature" : plain) + CreatureCard.EXTENSION;
    }

    /** Lets cards be dropped on {@code target}: the first card among the files dropped is replayed. */
    void acceptDrops(JComponent target) {
        target.setTransferHandler(new Drop());
    }

    /** The drop of a card from a file manager. */
    final class Drop extends TransferHandler {
        @Override
        public boolean canImport(TransferSupport support) {
            return support.isDataFlavorSupported(DataFlavor.javaFileListFlavor) && !model.busy();
        }

        @Override
        public boolean importData(TransferSupport support) {
            if (!canImport(support)) {
                return false;
            }
            List<?> files;
            try {
                files = (List<?>) support.getTransferable().getTransferData(DataFlavor.javaFileListFlavor);
            } catch (java.awt.datatransfer.UnsupportedFlavorException | IOException e) {
                return false;
            }
            for (Object dropped : files) {
                Path file = ((File) dropped).toPath();
                if (CreatureCard.isCard(file)) {
                    // After the drop has ended: a dialog must not hold the drag source waiting.
                    SwingUtilities.invokeLater(() -> openCard(file));
                    return true;
                }
            }
            SwingUtilities.invokeLater(() -> dialogs.note("Not a card", "Drop a creature card (*"
                    + CreatureCard.EXTENSION + ") to replay it; open a genome or population file with File > Open"
                    + " genome."));
            return false;
        }
    }

    void dispose() {
        background.shutdownNow();
        if (gallery() != null) {
            shown.dispose();
        }
    }
}
