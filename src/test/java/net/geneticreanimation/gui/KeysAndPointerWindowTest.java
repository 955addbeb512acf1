package net.geneticreanimation.gui;

import static net.geneticreanimation.gui.WindowScenarios.await;
import static net.geneticreanimation.gui.WindowScenarios.check;
import static net.geneticreanimation.gui.WindowScenarios.find;
import static net.geneticreanimation.gui.WindowScenarios.onEdt;

import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Robot;
import java.awt.event.KeyEvent;
import java.nio.file.Path;
import java.util.EnumSet;
import javax.swing.JCheckBox;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JList;
import javax.swing.JMenu;
import javax.swing.SwingUtilities;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The window's pointer and keyboard as a user meets them, with real pointer moves and key
 * presses on a (virtual) display: a pointer resting on the list never stops following, Space
 * and Enter tick a focused check box, and the View menu ticks the views asked for on the
 * command line. Tagged {@code window}.
 */
@Tag("window")
class KeysAndPointerWindowTest {
    @TempDir
    static Path shared;
    private static Path complete;
    private static Robot robot;
    private MainWindow window;

    @BeforeAll
    static void evolveOnce() throws Exception {
        if (GraphicsEnvironment.isHeadless()) {
            throw VirtualDisplay.unavailable("no DISPLAY is set and Xvfb could not be started (install the xvfb"
                    + " package, as scripts/test.sh does)", System.getenv());
        }
        complete = SmallRuns.run(SmallRuns.settings("seed=4", "population=6", "generations=4", "lifespan=1200"),
                shared.resolve("complete"));
        robot = new Robot();
        robot.setAutoDelay(20);
    }

    @AfterEach
    void closeTheWindows() throws Exception {
        WindowScenarios.closeAll();
    }

    private void open(ViewerRequest request) throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            window = new MainWindow(request, problem -> { });
            window.open();
        });
        await("the window is shown", () -> onEdt(() -> window.isShowing()));
    }

    @Test
    void viewBrainIsTickedWhenTheBrainIsShownFromTheCommandLine() throws Exception {
        open(ViewerRequest.showing(RunHistory.read(complete), 1, "test").showingViews(EnumSet.of(View.BRAIN)));
        check(onEdt(() -> window.model().shows(View.BRAIN)), "the brain is shown");
        JCheckBoxMenuItem item = onEdt(() -> brainItem());
        check(onEdt(item::isSelected), "View > Brain is ticked");
        SwingUtilities.invokeAndWait(item::doClick);
        check(onEdt(() -> !window.model().shows(View.BRAIN)), "the first click hides the brain");
        check(onEdt(() -> !item.isSelected()), "and unticks it");
    }

    private JCheckBoxMenuItem brainItem() {
        for (int m = 0; m < window.getJMenuBar().getMenuCount(); m++) {
            JMenu menu = window.getJMenuBar().getMenu(m);
            for (int i = 0; i < menu.getItemCount(); i++) {
                if (menu.getItem(i) instanceof JCheckBoxMenuItem box && box.getText().equals(View.BRAIN.label())) {
                    return box;
                }
            }
        }
        throw new AssertionError("no View > Brain");
    }

    /** The pointer comes to rest on the list while an old generation plays: following resumes all the same. */
    @Test
    void aPointerRestingOnTheGenerationListDoesNotStopFollowing() throws Exception {
        open(ViewerRequest.showing(RunHistory.read(complete), 1, "test"));
        ViewerModel model = window.model();
        await("the newest is replayed", () -> onEdt(() -> model.replayedGeneration() == 3));
        SwingUtilities.invokeAndWait(() -> model.chooseGeneration(0));
        SwingUtilities.invokeAndWait(() -> model.player().setSpeed(ReplaySpeed.QUARTER));
        // The pointer moves onto the list, then rests there.
        Point row = onEdt(() -> {
            JList<?> rows = window.generationList().rows();
            java.awt.Rectangle cell = rows.getCellBounds(1, 1);
            Point origin = rows.getLocationOnScreen();
            return new Point(origin.x + cell.x + cell.width / 2, origin.y + cell.y + cell.height / 2);
        });
        robot.mouseMove(row.x - 20, row.y);
        robot.mouseMove(row.x, row.y);
        robot.waitForIdle();
        check(onEdt(() -> window.generationList().held()), "a moving pointer holds the list");
        SwingUtilities.invokeAndWait(() -> {
            model.setFollowNewest(true);
            model.player().setSpeed(ReplaySpeed.FASTEST);
        });
        await("the replay ends", () -> onEdt(() -> model.player().atEnd()));
        await("following goes on under the resting pointer", () -> onEdt(() -> model.replayedGeneration() == 3));
        check(onEdt(() -> !window.generationList().held()), "a resting pointer holds nothing");
        Point now = java.awt.MouseInfo.getPointerInfo().getLocation();
        check(now.equals(row), "the pointer never left the list: " + now);
    }

    @Test
    void spaceAndEnterTickAFocusedCheckBoxAndSpaceElsewhereStillPlays() throws Exception {
        open(ViewerRequest.showing(RunHistory.read(complete), 1, "test"));
        ViewerModel model = window.model();
        await("the newest is replayed", () -> onEdt(() -> model.replayedGeneration() == 3));
        SwingUtilities.invokeAndWait(() -> window.model().stop());
        SettingInput.Choices inputs = (SettingInput.Choices) onEdt(() -> window.settingsPanel().input(Setting.INPUTS));
        String name = onEdt(() -> window.settingsPanel().input(Setting.INPUTS).text().split(",")[0]);
        JCheckBox box = onEdt(() -> inputs.box(name));
        check(onEdt(box::isSelected), name + " starts ticked");
        SwingUtilities.invokeAndWait(() -> {
            window.toFront();
            box.requestFocus();
        });
        await("the check box has the focus", () -> onEdt(box::isFocusOwner));
        boolean playing = onEdt(() -> model.player().playing());
        key(KeyEvent.VK_SPACE);
        await("Space unticks it", () -> onEdt(() -> !box.isSelected()));
        check(onEdt(() -> model.player().playing()) == playing, "Space did not play or pause the replay");
        check(onEdt(() -> !window.settingsPanel().input(Setting.INPUTS).text().contains(name)), "the input is off");
        key(KeyEvent.VK_ENTER);
        await("Enter ticks it again", () -> onEdt(box::isSelected));
        check(onEdt(() -> window.settingsPanel().input(Setting.INPUTS).text().contains(name)), "the input is on");
        check(onEdt(() -> box.getBorder() != null && box.isBorderPainted()), "the focused check box shows its focus");
        JCheckBox evolveBody = onEdt(() -> find(window.settingsPanel(), JCheckBox.class, Setting.EVOLVE_BODY.key()));
        SwingUtilities.invokeAndWait(() -> evolveBody.requestFocus());
        await("evolve body has the focus", () -> onEdt(evolveBody::isFocusOwner));
        boolean before = onEdt(evolveBody::isSelected);
        key(KeyEvent.VK_SPACE);
        await("Space ticks evolve body", () -> onEdt(() -> evolveBody.isSelected() != before));
        SwingUtilities.invokeAndWait(() -> window.replayPanel().world().requestFocus());
        await("the world has the focus", () -> onEdt(() -> window.replayPanel().world().isFocusOwner()));
        key(KeyEvent.VK_SPACE);
        await("Space in the world plays or pauses", () -> onEdt(() -> model.player().playing() != playing));
    }

    /** At the edges: rows of the list at 900 x 600, the brain as tall as the world at 1600 x 975, the window on screen. */
    @Test
    void theLayoutHoldsAtTheMinimumAndAtALargeSize() throws Exception {
        open(ViewerRequest.showing(RunHistory.read(complete), 1, "test").showingViews(EnumSet.of(View.BRAIN)));
        java.awt.Rectangle room = java.awt.GraphicsEnvironment.getLocalGraphicsEnvironment().getMaximumWindowBounds();
        check(onEdt(() -> window.getWidth() <= Math.max(900, room.width) && window.getHeight() <= Math.max(600,
                room.height)), "the window opens no larger than the screen's room " + room);
        SwingUtilities.invokeAndWait(() -> {
            window.setSize(900, 600);
            window.validate();
        });
        await("the window is 900 x 600", () -> onEdt(() -> window.getWidth() == 900 && window.getHeight() == 600));
        int rows = onEdt(() -> {
            JList<?> list = window.generationList().rows();
            return window.generationList().getViewport().getHeight() / list.getFixedCellHeight();
        });
        check(rows >= GenerationList.MIN_ROWS - 1, "the list shows at least " + (GenerationList.MIN_ROWS - 1)
                + " rows at 900 x 600: " + rows);
        SwingUtilities.invokeAndWait(() -> {
            window.setSize(1600, 975);
            window.validate();
        });
        await("the window is 1600 x 975", () -> onEdt(() -> window.getWidth() == 1600 && window.getHeight() == 975));
        await("the brain is as tall as it is wide, and larger than 240 px", () -> onEdt(() -> {
            window.validate();
            BrainView brain = window.replayPanel().brain();
            return brain.getHeight() > 300 && Math.abs(brain.getWidth() - brain.getHeight()) <= 2;
        }));
    }

    /** The chart says what to do before there is a generation to draw. */
    @Test
    void theEmptyChartSaysWhatToDo() throws Exception {
        open(ViewerRequest.starting(net.geneticreanimation.io.RunConfig.defaults(), 1, java.util.Optional.empty(),
                "test"));
        String message = onEdt(() -> window.chartView().chart().plot().plot().getNoDataMessage());
        check(FitnessChart.EMPTY.equals(message), "the chart's message: " + message);
        java.awt.image.BufferedImage picture = onEdt(() -> window.chartView().chart().render(800, 400));
        check(net.geneticreanimation.testing.Pixels.count(picture, net.geneticreanimation.render.Palette.LABEL, 30) > 100,
                "the message is drawn");
    }

    /** A real click on another animal of the whole generation replays that one, exactly. */
    @Test
    void clickingAnAnimalOfTheWholeGenerationReplaysIt() throws Exception {
        open(ViewerRequest.showing(RunHistory.read(complete), 1, "test").showingViews(EnumSet.of(View.WHOLE_GENERATION)));
        ViewerModel model = window.model();
        await("the newest is replayed", () -> onEdt(() -> model.replayedGeneration() == 3));
        SwingUtilities.invokeAndWait(() -> model.player().setSpeed(ReplaySpeed.FASTEST));
        await("the replay and its generation end", () -> onEdt(() -> model.player().atEnd()
                && model.player().companionFrames().size() == model.player().companions()));
        WorldView world = onEdt(() -> window.replayPanel().world());
        // A point of the view over another animal, found as the view draws it now.
        Point spot = onEdt(() -> {
            for (int y = 0; y < world.getHeight(); y += 2) {
                for (int x = 0; x < world.getWidth(); x += 2) {
                    if (world.otherAt(x, y) >= 0) {
                        return new Point(x, y);
                    }
                }
            }
            return null;
        });
        check(spot != null, "another animal is in view");
        check(onEdt(() -> !model.player().playing()), "the replay rests at its end");
        int expected = onEdt(() -> model.companionIndividual(model.player().companionShown(world.otherAt(spot.x,
                spot.y))));
        Point origin = onEdt(world::getLocationOnScreen);
        robot.mouseMove(origin.x + spot.x, origin.y + spot.y);
        robot.mousePress(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        await("the animal clicked is replayed", () -> onEdt(() -> model.replayedIndividual() == expected));
        SwingUtilities.invokeAndWait(() -> model.player().setSpeed(ReplaySpeed.FASTEST));
        await("its replay ends", () -> onEdt(() -> model.player().atEnd()));
        double recorded = onEdt(() -> model.generation(3).orElseThrow().individuals().get(expected).fitness());
        double replayed = onEdt(() -> window.replayPanel().world().frame().fitness());
        check(Double.compare(recorded, replayed) == 0, "replayed " + replayed + " is the recorded " + recorded);
    }

    private static void key(int code) {
        robot.keyPress(code);
        robot.keyRelease(code);
        robot.waitForIdle();
    }
}
