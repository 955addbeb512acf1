package net.geneticreanimation.gui;

import static net.geneticreanimation.gui.WindowScenarios.await;
import static net.geneticreanimation.gui.WindowScenarios.check;
import static net.geneticreanimation.gui.WindowScenarios.onEdt;

import java.awt.Component;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Window;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JTextField;
import javax.swing.SwingUtilities;
import net.geneticreanimation.cli.Version;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.gui.editor.BodyDraft;
import net.geneticreanimation.gui.editor.Selection;
import net.geneticreanimation.gui.editor.window.EditorWindow;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.testing.Folders;
import net.geneticreanimation.testing.Pixels;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The body editor driven as a user drives it, with real pointer drags and key presses on a real
 * (virtual) X display: a body built from nothing, joined, its leg mirrored, undone to nothing
 * and redone, saved; an overlap flagged on the canvas and refused by Save; Evolve this body
 * starting a run in the main window that holds the body and is byte for byte the run
 * {@code evolve --body FILE} makes of the saved file. Tagged {@code window} (see
 * {@link WindowInteractionTest}).
 */
@Tag("window")
class BodyEditorWindowTest {
    /** The window's settings, {@code SmallRuns.config(2, 6, 300, 1)}, as options of {@code evolve}. */
    private static final List<String> RUN = List.of("--seed", "1", "--population", "6", "--generations", "2",
            "--lifespan", "300", "--mutation-rate", "0.2");

    @TempDir
    Path temp;
    private Robot robot;
    private EditorWindow editor;

    @AfterEach
    void closeTheWindows() throws Exception {
        WindowScenarios.closeAll();
    }

    @Test
    void aBodyBuiltByHandIsSavedFlaggedWhenWrongAndEvolvedAsTheCommandLineEvolvesItsFile() throws Exception {
        if (GraphicsEnvironment.isHeadless()) {
            throw VirtualDisplay.unavailable("no DISPLAY is set and Xvfb could not be started", System.getenv());
        }
        robot = new Robot();
        robot.setAutoDelay(15);
        Path file = temp.resolve("crawler.body");
        Path windowRun = temp.resolve("window-run");
        AtomicReference<MainWindow> main = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            main.set(new MainWindow(ViewerRequest.starting(SmallRuns.config(2, 6, 300, 1), 1, Optional.of(windowRun),
                    Version.current()), problem -> { }));
            main.get().open();
            editor = main.get().bodies().edit(BodyDraft.empty("crawler"), Optional.of(file));
        });
        await("the editor is shown", () -> onEdt(() -> editor.isShowing() && editor.isFocused()));
        robot.waitForIdle();
        click(-200, 80, 0);

        // Three parts, each a box dragged on the grid (10 px): a torso and a two-part leg.
        key(KeyEvent.VK_P, 0);
        drag(-340, 130, -260, 140);
        drag(-340, 150, -330, 160);
        drag(-340, 170, -330, 180);
        key(KeyEvent.VK_V, 0);
        check(onEdt(() -> editor.editor().draft().parts().size()) == 3, "three parts: " + draft().parts());
        check(draft().parts().get(0).equals(new BodyDefinition.Part("p0", 80, 10, -300, 135, 0, 1)),
                "the torso as dragged: " + draft().parts().get(0));
        check(problem().contains("part p1 is not joined to part p0"), "the unjoined leg is flagged: " + problem());

        // Two joints: select two parts, J, click the point in their gap.
        join(0, 1, -335, 145);
        join(1, 2, -335, 165);
        check(problem().startsWith("A body: 3 parts, 2 joints"), "a body: " + problem());
        BodyDraft built = draft();

        // The leg mirrored to the other side of the torso.
        click(-335, 155, 0);
        click(-335, 175, InputEvent.SHIFT_DOWN_MASK);
        key(KeyEvent.VK_M, InputEvent.CTRL_DOWN_MASK);
        BodyDraft mirrored = draft();
        check(mirrored.parts().size() == 5 && mirrored.joints().size() == 4, "the leg mirrored: " + mirrored);
        check(mirrored.parts().get(3).xPx() == -265 && mirrored.joints().get(2).xPx() == -265,
                "mirrored about the torso's middle: " + mirrored.parts().get(3) + ", " + mirrored.joints().get(2));
        check(mirrored.body().isPresent(), "the mirrored body is valid: " + problem());

        // Undo every edit back to nothing, then redo them all.
        for (int k = 0; k < 6; k++) {
            key(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK);
        }
        check(draft().parts().isEmpty() && !onEdt(() -> editor.editor().canUndo()), "undone to empty: " + draft());
        for (int k = 0; k < 6; k++) {
            key(KeyEvent.VK_Y, InputEvent.CTRL_DOWN_MASK);
            if (k == 4) {
                check(draft().equals(built), "redone to the joined body");
            }
        }
        check(draft().equals(mirrored), "redone to the mirrored body");

        // Saved, and the file reads back to the same body.
        key(KeyEvent.VK_S, InputEvent.CTRL_DOWN_MASK);
        await("the body is saved", () -> Files.exists(file));
        BodyDefinition saved = BodyFile.read(file);
        check(saved.equals(draft().body().orElseThrow()), "the file reads back to the body: " + Files.readString(file));
        check(saved.equals(mirrored.named("crawler").body().orElseThrow()), "the saved body is the mirrored one");
        byte[] bytes = Files.readAllBytes(file);
        FileTime written = Files.getLastModifiedTime(file);

        // A selected part's corner handle resizes it (the opposite corner stays), its round handle turns it.
        click(-300, 135, 0);
        drag(-260, 140, -250, 140);
        check(draft().parts().get(0).equals(new BodyDefinition.Part("p0", 90, 10, -295, 135, 0, 1)),
                "resized by its corner: " + draft().parts().get(0));
        key(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK);
        Point end = onEdt(() -> editor.pointOnScreen(-260, 135));
        Point up = onEdt(() -> editor.pointOnScreen(-260, 125));
        drag(new Point(end.x + 14, end.y), up);
        check(draft().parts().get(0).angle() == -0.26, "turned by its handle: " + draft().parts().get(0));
        key(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK);
        check(draft().body().orElseThrow().equals(saved), "the resizing and turning undone");

        // The arrows nudge the selection by a pixel, with Shift by a grid step; Try it drops the body.
        click(-300, 135, 0);
        key(KeyEvent.VK_RIGHT, 0);
        check(draft().parts().get(0).xPx() == -299, "nudged by a pixel: " + draft().parts().get(0));
        key(KeyEvent.VK_UP, InputEvent.SHIFT_DOWN_MASK);
        check(draft().parts().get(0).yPx() == 125, "nudged by a grid step: " + draft().parts().get(0));
        key(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK);
        key(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK);
        check(draft().body().orElseThrow().equals(saved), "the nudges undone");
        // A box dragged on empty ground selects the leg (and its knee); a drag moves them together.
        drag(-347, 147, -323, 183);
        check(onEdt(() -> editor.editor().selection()).equals(new Selection(
                List.of(1, 2), List.of(1))), "the leg selected: " + onEdt(() -> editor.editor().selection()));
        drag(-335, 155, -345, 155);
        check(draft().parts().get(1).xPx() == -345 && draft().parts().get(2).xPx() == -345
                && draft().joints().get(1).xPx() == -345 && draft().joints().get(0).xPx() == -335,
                "the leg and its knee moved together, the hip not: " + draft());
        key(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK);
        check(draft().body().orElseThrow().equals(saved), "the move undone");

        // Exact values in the fields: a part's density, a joint's drive and limits.
        click(-300, 135, 0);
        typeInto("part density", "2.5");
        check(draft().parts().get(0).density() == 2.5, "the density typed: " + draft().parts().get(0));
        click(-335, 145, 0);
        check(onEdt(() -> editor.editor().selection().joints()).equals(List.of(0)), "the hip selected");
        SwingUtilities.invokeAndWait(() -> WindowScenarios.find(editor.getContentPane(), JComboBox.class,
                "drive").setSelectedItem("servo"));
        clickOn(WindowScenarios.find(editor.getContentPane(), JCheckBox.class, "limits"));
        typeInto("lower limit", "-0.5");
        check(draft().joints().get(0).drive().equals(Optional.of(JointKind.SERVO))
                && draft().joints().get(0).limits().equals(Optional.of(
                new BodyDefinition.AngleLimits(-0.5, 1))), "the drive and limits chosen: " + draft().joints().get(0));
        for (int k = 0; k < 4; k++) {
            key(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK);
        }
        check(draft().body().orElseThrow().equals(saved), "the typed values undone");
        click(-200, 80, 0);
        key(KeyEvent.VK_F9, 0);
        await("the body is tried", () -> onEdt(() -> editor.lastTry() != null));
        check(!onEdt(() -> editor.lastTry().broke()) && onEdt(() -> editor.statusText())
                .contains("no part broke the sane-speed rule"), "tried, it breaks nothing: " + onEdt(editor::statusText));

        // An overlap (the mirrored shin dragged up onto its thigh) is flagged on the canvas and blocks saving.
        drag(-265, 175, -265, 155);
        check(problem().contains("part p2-m overlaps part p1-m at rest"), "the overlap is flagged: " + problem());
        BufferedImage canvas = onEdt(() -> editor.canvasPicture());
        Point shin = onEdt(() -> canvasPoint(-265, 155));
        Rectangle around = new Rectangle(shin.x - 30, shin.y - 30, 60, 60);
        check(Pixels.count(canvas, around, EditorWindow.FAULT, 10) > 20, "the part at fault is outlined in red");
        check(!onEdt(() -> editor.canSave()), "Save is off");
        click(-200, 80, 0);
        key(KeyEvent.VK_F8, 0);
        check(onEdt(() -> editor.editor().selection()).equals(
                Selection.part(4)), "F8 selects the part at fault");
        key(KeyEvent.VK_S, InputEvent.CTRL_DOWN_MASK);
        check(Arrays.equals(Files.readAllBytes(file), bytes) && Files.getLastModifiedTime(file)
                .equals(written), "nothing saved");
        key(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK);
        check(onEdt(() -> editor.canSave()), "undone, the body can be saved again");

        // Zoomed in about the middle, and panned by a drag of the right button.
        Point a = onEdt(() -> editor.pointOnScreen(-300, 135));
        Point b = onEdt(() -> editor.pointOnScreen(-200, 135));
        key(KeyEvent.VK_EQUALS, InputEvent.CTRL_DOWN_MASK);
        Point zoomedA = onEdt(() -> editor.pointOnScreen(-300, 135));
        Point zoomedB = onEdt(() -> editor.pointOnScreen(-200, 135));
        check(Math.abs((zoomedB.x - zoomedA.x) - 1.25 * (b.x - a.x)) <= 2, "zoomed by 1.25: " + (b.x - a.x) + " px to "
                + (zoomedB.x - zoomedA.x));
        robot.mouseMove(zoomedA.x, zoomedA.y + 100);
        robot.mousePress(InputEvent.BUTTON3_DOWN_MASK);
        robot.mouseMove(zoomedA.x + 20, zoomedA.y + 100);
        robot.mouseMove(zoomedA.x + 40, zoomedA.y + 130);
        robot.mouseRelease(InputEvent.BUTTON3_DOWN_MASK);
        robot.waitForIdle();
        Point panned = onEdt(() -> editor.pointOnScreen(-300, 135));
        check(panned.x == zoomedA.x + 40 && panned.y == zoomedA.y + 30, "panned by the drag: " + zoomedA + " to "
                + panned);
        check(draft().body().orElseThrow().equals(saved), "zooming and panning change no body");

        // Evolve this body: a run in the main window whose run.properties holds the body.
        key(KeyEvent.VK_F5, 0);
        ViewerModel model = main.get().model();
        await("the run starts", () -> Files.exists(windowRun.resolve(RunFolder.SETTINGS)));
        await("the run ends", () -> onEdt(() -> !model.busy()) && Files.readAllLines(windowRun.resolve("stats.csv"))
                .size() == 3);
        List<String> settings = Files.readAllLines(windowRun.resolve(RunFolder.SETTINGS));
        check(settings.contains("body=" + BodyFile.inline(saved)), "run.properties holds the body: " + settings);
        Folders.assertIdentical(windowRun, SmallRuns.evolve(RUN.toArray(String[]::new)).and("--body", file.toString())
                .into(temp.resolve("command-line-run")));
    }

    @Test
    void ctrlBInTheMainWindowOpensTheEditorOnANewBody() throws Exception {
        if (GraphicsEnvironment.isHeadless()) {
            throw VirtualDisplay.unavailable("no DISPLAY is set and Xvfb could not be started", System.getenv());
        }
        robot = new Robot();
        AtomicReference<MainWindow> main = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            main.set(new MainWindow(ViewerRequest.starting(SmallRuns.config(2, 6, 300, 1), 1, Optional.empty(),
                    Version.current()), problem -> { }));
            main.get().open();
        });
        await("the window has the focus", () -> onEdt(() -> main.get().isFocused()));

        key(KeyEvent.VK_B, InputEvent.CTRL_DOWN_MASK);

        await("an editor opens", () -> onEdt(() -> Arrays.stream(Window.getWindows())
                .anyMatch(w -> w instanceof EditorWindow e && e.isShowing())));
        EditorWindow opened = onEdt(() -> (EditorWindow) Arrays.stream(Window.getWindows())
                .filter(w -> w instanceof EditorWindow e && e.isShowing()).findFirst().orElseThrow());
        check(onEdt(() -> opened.editor().draft().parts().isEmpty() && opened.editor().file().isEmpty()),
                "a new body, of no file yet");
        check(onEdt(() -> !opened.canSave() && opened.problemText().contains("a body needs at least 2 parts")),
                "an empty body cannot be saved: " + onEdt(opened::problemText));
    }

    private BodyDraft draft() throws Exception {
        return onEdt(() -> editor.editor().draft());
    }

    private String problem() throws Exception {
        return onEdt(() -> editor.problemText());
    }

    private Point canvasPoint(double x, double y) {
        Point screen = editor.pointOnScreen(x, y);
        SwingUtilities.convertPointFromScreen(screen, editorCanvas());
        return screen;
    }

    private Component editorCanvas() {
        return WindowScenarios.find(editor.getContentPane(), JComponent.class, "body canvas");
    }

    /** A click on the field called {@code name}, its text replaced by {@code text} typed, then Enter. */
    private void typeInto(String name, String text) throws Exception {
        clickOn(WindowScenarios.find(editor.getContentPane(), JTextField.class, name));
        key(KeyEvent.VK_A, InputEvent.CTRL_DOWN_MASK);
        for (char c : text.toCharArray()) {
            key(c == '-' ? KeyEvent.VK_MINUS : c == '.' ? KeyEvent.VK_PERIOD : KeyEvent.VK_0 + (c - '0'), 0);
        }
        key(KeyEvent.VK_ENTER, 0);
    }

    private void clickOn(Component component) throws Exception {
        Point p = onEdt(() -> {
            Point on = component.getLocationOnScreen();
            return new Point(on.x + component.getWidth() / 2, on.y + component.getHeight() / 2);
        });
        robot.mouseMove(p.x, p.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
    }

    private void join(int a, int b, double x, double y) throws Exception {
        BodyDraft before = draft();
        click(center(a), 0);
        click(center(b), InputEvent.SHIFT_DOWN_MASK);
        key(KeyEvent.VK_J, 0);
        click(x, y, 0);
        check(draft().joints().size() == before.joints().size() + 1, "a joint added: " + draft().joints());
    }

    private double[] center(int part) throws Exception {
        BodyDefinition.Part p = draft().parts().get(part);
        return new double[] {p.xPx(), p.yPx()};
    }

    private void click(double[] at, int modifiers) throws Exception {
        click(at[0], at[1], modifiers);
    }

    private void click(double x, double y, int modifiers) throws Exception {
        Point p = onEdt(() -> editor.pointOnScreen(x, y));
        robot.mouseMove(p.x, p.y);
        hold(modifiers, true);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        hold(modifiers, false);
        robot.waitForIdle();
    }

    /** A drag with the left button from one arena point to another, in steps, as a hand moves. */
    private void drag(double x0, double y0, double x1, double y1) throws Exception {
        drag(onEdt(() -> editor.pointOnScreen(x0, y0)), onEdt(() -> editor.pointOnScreen(x1, y1)));
    }

    private void drag(Point from, Point to) {
        robot.mouseMove(from.x, from.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int k = 1; k <= 8; k++) {
            robot.mouseMove(from.x + (to.x - from.x) * k / 8, from.y + (to.y - from.y) * k / 8);
        }
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
    }

    private void key(int code, int modifiers) {
        hold(modifiers, true);
        robot.keyPress(code);
        robot.keyRelease(code);
        hold(modifiers, false);
        robot.waitForIdle();
    }

    private void hold(int modifiers, boolean down) {
        for (int[] modifier : new int[][] {{InputEvent.CTRL_DOWN_MASK, KeyEvent.VK_CONTROL},
            {InputEvent.SHIFT_DOWN_MASK, KeyEvent.VK_SHIFT}}) {
            if ((modifiers & modifier[0]) != 0) {
                if (down) {
                    robot.keyPress(modifier[1]);
                } else {
                    robot.keyRelease(modifier[1]);
                }
            }
        }
    }
}
