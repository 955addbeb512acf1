package net.geneticreanimation.gui;

import static net.geneticreanimation.gui.WindowScenarios.await;
import static net.geneticreanimation.gui.WindowScenarios.awaitDialog;
import static net.geneticreanimation.gui.WindowScenarios.check;

import java.util.Optional;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.JDialog;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JOptionPane;
import javax.swing.SwingUtilities;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.render.WormIcon;

/**
 * Run by {@link AboutWindowTest} as a program of its own on a (virtual) X display: opens the
 * window, checks it carries the icon at every size, chooses Help &gt; About and checks what the
 * dialog says, including the display scale given as {@code args[0]} (percent). Prints
 * {@code PASS} and exits 0, or prints what went wrong and exits 1.
 */
final class AboutScenario {

    private AboutScenario() {
    }

    public static void main(String[] args) {
        try {
            String scale = args[0];
            AtomicReference<MainWindow> window = new AtomicReference<>();
            SwingUtilities.invokeAndWait(() -> {
                window.set(new MainWindow(ViewerRequest.starting(RunConfig.defaults(), 1, Optional.empty(), "9.8.7"), problem -> { }));
                window.get().open();
            });
            await("the window is shown", () -> WindowScenarios.onEdt(() -> window.get().isShowing()));
            int icons = WindowScenarios.onEdt(() -> window.get().getIconImages().size());
            check(icons == WormIcon.SIZES.size(), "the window has " + icons + " icon sizes");
            JMenuItem about = WindowScenarios.onEdt(() -> {
                JMenuBar bar = window.get().getJMenuBar();
                JMenu help = bar.getMenu(bar.getMenuCount() - 1);
                check("Help".equals(help.getText()), "the last menu is " + help.getText());
                return help.getItem(0);
            });
            check("About".equals(about.getText()), "Help's item is " + about.getText());
            SwingUtilities.invokeLater(about::doClick);
            JDialog dialog = awaitDialog("About Genetic Reanimation");
            String message = WindowScenarios.onEdt(() ->
                    String.valueOf(WindowScenarios.find(dialog, JOptionPane.class).getMessage()));
            check(message.startsWith("Genetic Reanimation 9.8.7\n"), "About says: " + message);
            check(message.contains("Display scale: " + scale + " %"), "About says: " + message);
            SwingUtilities.invokeLater(() -> WindowScenarios.find(dialog, JOptionPane.class).setValue(JOptionPane.OK_OPTION));
            await("the dialog is gone", () -> WindowScenarios.onEdt(() -> !dialog.isShowing()));
            SwingUtilities.invokeAndWait(() -> window.get().dispose());
            System.out.println("PASS");
            System.out.flush();
            System.exit(0);
        } catch (Throwable e) {
            System.out.println("FAIL: " + e);
            e.printStackTrace(System.out);
            System.out.flush();
            System.exit(1);
        }
    }
}
