package net.geneticreanimation.gui;

import static net.geneticreanimation.gui.WindowScenarios.await;
import static net.geneticreanimation.gui.WindowScenarios.awaitDialog;
import static net.geneticreanimation.gui.WindowScenarios.check;
import static net.geneticreanimation.gui.WindowScenarios.find;
import static net.geneticreanimation.gui.WindowScenarios.onEdt;

import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.datatransfer.DataFlavor;
import java.awt.datatransfer.Transferable;
import java.awt.event.InputEvent;
import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.stream.Stream;
import javax.swing.Action;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JTextField;
import javax.swing.SwingUtilities;
import javax.swing.TransferHandler;
import net.geneticreanimation.io.CreatureCard;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.sim.ReplayFrame;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Creature cards in the real window, on a display: File &gt; Export creature writes the replayed
 * individual into the cards folder, File &gt; Open genome and a drop replay a card exactly, and
 * File &gt; Gallery shows the shipped recordings and the cards, a click replaying one.
 */
@Tag("window")
class CardWindowTest {
    /** The shipped recordings, found as the window finds them. */
    private static final Path RECORDINGS = CardActions.Shelves.of(net.geneticreanimation.io.Installation.current())
            .recordings().orElseThrow();
    private static Robot robot;
    private MainWindow window;

    @TempDir
    Path cards;

    @BeforeAll
    static void needsADisplay() throws Exception {
        if (GraphicsEnvironment.isHeadless()) {
            throw VirtualDisplay.unavailable("no DISPLAY is set and Xvfb could not be started (install the xvfb"
                    + " package, as scripts/test.sh does)", System.getenv());
        }
        robot = new Robot();
        robot.setAutoDelay(20);
    }

    @AfterEach
    void closeTheWindows() throws Exception {
        WindowScenarios.closeAll();
    }

    private void openReplaying(Path file) throws Exception {
        WindowScenarios.closeAll();
        SavedGenome saved = SavedGenome.load(file, Optional.empty(), Optional.empty());
        SwingUtilities.invokeAndWait(() -> {
            window = new MainWindow(ViewerRequest.replaying(saved, 1, "test"), problem -> { });
            window.cards().useShelves(new CardActions.Shelves(Optional.of(RECORDINGS), cards));
            window.open();
        });
        await("the window is shown", () -> onEdt(() -> window.isShowing()));
        await("the file is replayed", () -> onEdt(() -> window.model().replayed() != null));
    }

    private Action cardAction(String name) throws Exception {
        return onEdt(() -> window.cards().menu().stream().filter(a -> name.equals(a.getValue(Action.NAME)))
                .findFirst().orElseThrow());
    }

    /** Plays the replay to its end at the fastest pace and checks the view says exact match. */
    private void replaysExactly(String what) throws Exception {
        SwingUtilities.invokeAndWait(() -> window.model().player().setSpeed(ReplaySpeed.FASTEST));
        await("the replay of " + what + " ends", () -> onEdt(() -> window.model().player().atEnd()));
        ReplayFrame last = onEdt(() -> window.replayPanel().world().frame());
        check(last.finished() && last.matchesRecord(), what + " replays to its recorded fitness exactly: "
                + last.fitness());
    }

    private Path exportedCard(String name) throws Exception {
        Action export = cardAction("Export creature...");
        check(onEdt(export::isEnabled), "Export creature is enabled while a genome is replayed");
        SwingUtilities.invokeLater(() -> export.actionPerformed(null));
        JDialog dialog = awaitDialog("Export the creature");
        JFileChooser chooser = onEdt(() -> find(dialog, JFileChooser.class));
        check(onEdt(() -> chooser.getCurrentDirectory().toPath().equals(cards.toAbsolutePath())),
                "the chooser opens in the cards folder: " + onEdt(chooser::getCurrentDirectory));
        SwingUtilities.invokeAndWait(() -> find(dialog, JTextField.class, "card name").setText(name));
        SwingUtilities.invokeAndWait(() -> find(dialog, JTextField.class, "card note").setText("from the window"));
        SwingUtilities.invokeLater(chooser::approveSelection);
        await("the chooser is gone", () -> onEdt(() -> !dialog.isShowing()));
        await("a card is in the cards folder", () -> cardFiles().size() == 1);
        return cardFiles().get(0);
    }

    private List<Path> cardFiles() throws Exception {
        try (Stream<Path> all = Files.list(cards)) {
            return all.filter(CreatureCard::isCard).toList();
        }
    }

    @Test
    void exportWritesTheReplayedIndividualIntoTheCardsFolder() throws Exception {
        Path best = RECORDINGS.resolve("tumbler").resolve("best.txt");
        openReplaying(best);

        Path card = exportedCard("Tumbling Tom");

        CreatureCard read = CreatureCard.read(card);
        SavedGenome source = SavedGenome.load(best, Optional.empty(), Optional.empty());
        check(read.name().equals("Tumbling Tom") && read.note().equals("from the window"), "named and noted");
        check(read.genome().equals(source.genome()), "the card holds the replayed genome");
        check(read.config().equals(source.config()), "the card holds the replayed genome's settings");
        check(Double.compare(read.recordedFitness(), source.recordedFitness()) == 0, "and its recorded fitness");
    }

    @Test
    void aCardOpenedOrDroppedOnTheWindowReplaysExactly() throws Exception {
        openReplaying(RECORDINGS.resolve("hopper").resolve("best.txt"));
        Path card = exportedCard("Hop");
        openReplaying(RECORDINGS.resolve("roller").resolve("best.txt"));

        SwingUtilities.invokeLater(() -> window.files().menu().get(0).actionPerformed(null));
        JDialog open = awaitDialog("Open a genome or population file");
        JFileChooser chooser = onEdt(() -> find(open, JFileChooser.class));
        SwingUtilities.invokeLater(() -> {
            chooser.setSelectedFile(card.toFile());
            chooser.approveSelection();
        });
        await("the card is replayed", () -> onEdt(() -> window.model().replayed().caption().endsWith(
                card.getFileName() + " #0")));
        replaysExactly("the opened card");

        // As `replay CARD` opens the window.
        openReplaying(card);
        replaysExactly("the card the window was opened on");

        openReplaying(RECORDINGS.resolve("roller").resolve("best.txt"));
        TransferHandler drop = onEdt(() -> window.getRootPane().getTransferHandler());
        boolean taken = onEdt(() -> drop.importData(new TransferHandler.TransferSupport(window.getRootPane(),
                files(card.toFile()))));
        check(taken, "the drop of a card is taken");
        await("the dropped card is replayed", () -> onEdt(() -> window.model().replayed().caption().endsWith(
                card.getFileName() + " #0")));
        replaysExactly("the dropped card");
    }

    @Test
    void theGalleryShowsRecordingsAndCardsAndAClickReplaysOne() throws Exception {
        openReplaying(RECORDINGS.resolve("starfish").resolve("best.txt"));
        Path card = exportedCard("Star");
        long recordings;
        try (Stream<Path> all = Files.list(RECORDINGS)) {
            recordings = all.filter(folder -> Files.isRegularFile(folder.resolve("best.txt"))).count();
        }

        Action open = cardAction("Gallery...");
        SwingUtilities.invokeLater(() -> open.actionPerformed(null));
        JDialog dialog = awaitDialog("Gallery");
        Gallery gallery = onEdt(() -> window.cards().gallery());
        JList<GalleryEntry> tiles = gallery.tiles();
        await("every recording and the card are tiles", () -> onEdt(() -> tiles.getModel().getSize())
                == recordings + 1);
        await("every tile has its thumbnail", () -> onEdt(() -> {
            for (int i = 0; i < tiles.getModel().getSize(); i++) {
                if (!gallery.hasThumbnail(tiles.getModel().getElementAt(i))) {
                    return false;
                }
            }
            return true;
        }));
        check(onEdt(gallery::status).startsWith(recordings + " shipped, 1 of yours in " + cards), onEdt(
                gallery::status));
        int last = (int) recordings;
        String words = onEdt(() -> ((JLabel) tiles.getCellRenderer().getListCellRendererComponent(tiles,
                tiles.getModel().getElementAt(last), last, false, false)).getText());
        check(words.contains("Star") && words.contains("body starfish") && words.contains("task distance")
                && words.contains("fitness "), "the card's tile says its name, body, task and fitness: " + words);
        check(onEdt(() -> ((JLabel) tiles.getCellRenderer().getListCellRendererComponent(tiles, tiles.getModel()
                .getElementAt(0), 0, false, false)).getIcon() != null), "a tile shows its thumbnail");

        Point at = onEdt(() -> {
            tiles.ensureIndexIsVisible(last);
            Rectangle cell = tiles.getCellBounds(last, last);
            Point origin = tiles.getLocationOnScreen();
            return new Point(origin.x + cell.x + cell.width / 2, origin.y + cell.y + cell.height / 2);
        });
        robot.mouseMove(at.x, at.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        await("the card clicked is replayed", () -> onEdt(() -> window.model().replayed().caption().endsWith(
                card.getFileName() + " #0")));
        check(onEdt(dialog::isShowing), "the gallery stays open to choose another");
        replaysExactly("the card chosen in the gallery");
    }

    private static Transferable files(File... files) {
        return new Transferable() {
            @Override
            public DataFlavor[] getTransferDataFlavors() {
                return new DataFlavor[] {DataFlavor.javaFileListFlavor};
            }

            @Override
            public boolean isDataFlavorSupported(DataFlavor flavor) {
                return DataFlavor.javaFileListFlavor.equals(flavor);
            }

            @Override
            public Object getTransferData(DataFlavor flavor) {
                return List.of(files);
            }
        };
    }
}
