package net.geneticreanimation.gui;

import static net.geneticreanimation.gui.WindowScenarios.await;
import static net.geneticreanimation.gui.WindowScenarios.check;
import static net.geneticreanimation.gui.WindowScenarios.find;
import static net.geneticreanimation.gui.WindowScenarios.onEdt;

import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.nio.file.Path;
import java.util.EnumSet;
import java.util.Optional;
import javax.swing.SwingUtilities;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.render.MapPainter;
import net.geneticreanimation.search.EliteMap;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The map of behaviours in the real window, on a (virtual) display: a map-elites run folder
 * opened with the map shown draws its newest generation's map; a real click on a cell replays
 * that cell's elite, to its end and its recorded fitness, and outlines the cell. Tagged
 * {@code window}.
 */
@Tag("window")
class MapWindowTest {
    @TempDir
    static Path shared;
    private static Path run;
    private static Robot robot;
    private MainWindow window;

    @BeforeAll
    static void evolveOnce() throws Exception {
        if (GraphicsEnvironment.isHeadless()) {
            throw VirtualDisplay.unavailable("no DISPLAY is set and Xvfb could not be started (install the xvfb"
                    + " package, as scripts/test.sh does)", System.getenv());
        }
        run = SmallRuns.evolve(MapViewTest.OPTIONS).into(shared.resolve("map"));
        robot = new Robot();
        robot.setAutoDelay(20);
    }

    @AfterEach
    void closeTheWindows() throws Exception {
        WindowScenarios.closeAll();
    }

    @Test
    void aClickOnACellReplaysItsElite() throws Exception {
        ViewerRequest request = ViewerRequest.showing(RunHistory.read(run), 1, "test").showingViews(EnumSet.of(View.MAP));
        SwingUtilities.invokeAndWait(() -> {
            window = new MainWindow(request, problem -> { });
            window.open();
        });
        await("the window is shown", () -> onEdt(() -> window.isShowing()));
        ViewerModel model = window.model();
        MapView view = onEdt(() -> find(window.getContentPane(), MapView.class));
        int newest = onEdt(() -> model.generations().size() - 1);
        await("the newest generation's map is drawn", () -> onEdt(() -> view.isShowing() && view.shown() != null
                && view.shown().generation() == newest));
        EliteMap archive = EliteMap.read(run.resolve(RunFolder.archiveFileName(newest)));
        MapShown map = onEdt(view::shown);
        check(map.grid().filled() > 0, "the map has filled cells: " + map.grid().filled());
        await("the newest generation's best is replayed first", () -> onEdt(() -> model.replayed() != null));
        // A cell whose elite is not replayed yet, so that only the click can replay it.
        MapPainter.Cell target = null;
        for (int k = 0; k < map.elites().size() && target == null; k++) {
            MapShown.Elite elite = map.elites().get(k);
            if (elite != null && !elite.genome().equals(onEdt(() -> model.replayed().genome()))) {
                target = new MapPainter.Cell(k % map.grid().columns(), k / map.grid().columns());
            }
        }
        check(target != null, "a cell whose elite is not the one replayed");
        MapPainter.Cell cell = target;
        MapShown.Elite elite = map.eliteAt(cell).orElseThrow();
        Optional<EliteMap.Elite> inFile = archive.elites().stream().filter(e -> e.genome().equals(elite.genome()))
                .findFirst();
        check(inFile.isPresent() && inFile.get().cell()[0] == cell.column() && inFile.get().cell()[1] == cell.row(),
                "the archive file holds the cell's elite in that cell");
        Point at = onEdt(() -> {
            Rectangle bounds = MapPainter.cellBounds(map.grid(), view.canvas().getWidth(), view.canvas().getHeight(),
                    cell);
            Point origin = view.canvas().getLocationOnScreen();
            return new Point(origin.x + (int) bounds.getCenterX(), origin.y + (int) bounds.getCenterY());
        });
        robot.mouseMove(at.x, at.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        await("the click replays cell " + cell + "'s elite", () -> onEdt(() -> model.replayed() != null
                && model.replayed().genome().equals(elite.genome())));
        check(onEdt(() -> model.replayedGeneration() == elite.generation()
                && model.replayedIndividual() == elite.index()), "it is replayed as its generation ran it");
        check(onEdt(() -> view.marked().equals(Optional.of(cell))), "the cell is outlined");
        SwingUtilities.invokeAndWait(() -> model.player().setSpeed(ReplaySpeed.FASTEST));
        await("the replay ends", () -> onEdt(() -> model.player().atEnd()));
        ReplayFrame last = onEdt(() -> window.replayPanel().world().frame());
        check(last.finished() && Double.compare(last.fitness(), elite.fitness()) == 0, "replayed fitness "
                + last.fitness() + " equals the elite's " + elite.fitness());
        check(last.matchesRecord(), "the view says exact match");
        check(onEdt(() -> view.shown().generation() == newest), "the map stays on generation " + newest);
    }
}
