package net.geneticreanimation.gui;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.ExecutorService;
import javax.swing.SwingUtilities;
import javax.swing.filechooser.FileNameExtensionFilter;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.render.ChartTheme;
import net.geneticreanimation.render.ReplayGif;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * The window's pictures: the chart exported as a PNG and the replay recorded as a GIF, each
 * after a dialog of its options. The chart's dialog remembers the title typed and the theme
 * chosen; the GIF's offers what the window shows (the whole generation, the brain). A GIF is
 * simulated and encoded on the file thread. Confined to the Event Dispatch Thread, apart from
 * that thread.
 */
final class PictureActions {
    private final ViewerModel model;
    private final FileDialogs dialogs;
    private final FitnessChart chart;
    private final ExecutorService background;
    /** The title typed last for this run (null: the run's name), the run it was typed for, and the theme. */
    private String lastTitle;
    private RunIdentity titledRun;
    private boolean lastLight;

    PictureActions(ViewerModel model, FileDialogs dialogs, FitnessChart chart, ExecutorService background) {
        this.model = model;
        this.dialogs = dialogs;
        this.chart = chart;
        this.background = background;
    }

    private void showProblem(String title, String message) {
        dialogs.problem(title, message);
    }

    /**
     * Asks where to export the chart, titled (by default with the run folder's name) and dark as
     * shown or light for print.
     */
    void exportChart() {
        String name = model.runIdentity().name();
        boolean sameRun = model.runIdentity().equals(titledRun);
        javax.swing.JTextField title = new javax.swing.JTextField(sameRun && lastTitle != null ? lastTitle : name, 14);
        title.setName("chart title");
        javax.swing.JCheckBox light = new javax.swing.JCheckBox("Light, for print", lastLight);
        light.setName("light");
        javax.swing.JPanel options = new javax.swing.JPanel(new java.awt.GridLayout(0, 1, 0, 2));
        options.setBorder(javax.swing.BorderFactory.createTitledBorder("Chart"));
        options.add(new javax.swing.JLabel("Title"));
        options.add(title);
        options.add(light);
        Optional<Path> chosen = dialogs.save("Export the fitness chart",
                new FileNameExtensionFilter("PNG images (*.png)", "png"), ".png", null,
                (name.isEmpty() ? "fitness" : name + "-fitness") + ".png", wrapTop(options));
        lastTitle = title.getText();
        titledRun = model.runIdentity();
        lastLight = light.isSelected();
        if (chosen.isEmpty()) {
            return;
        }
        try {
            OutputFiles.check("", chosen.get(), List.of());
            String text = title.getText().strip();
            chart.writePng(chosen.get(), 1000, 500, text.isEmpty() ? null : text,
                    light.isSelected() ? ChartTheme.LIGHT : ChartTheme.DARK);
            model.setMessage("Chart saved to " + chosen.get() + ".");
        } catch (OutputFiles.Refused e) {
            showProblem("Cannot export", e.getMessage());
        } catch (IOException e) {
            showProblem("Cannot export", chosen.get() + ": " + e.getMessage());
        }
    }

    /** The GIF sizes offered: 1, 2 and 3 image pixels per original pixel. */
    static final String[] GIF_SIZES = {"480 x 160", "960 x 320", "1440 x 480"};

    /**
     * The name suggested for a GIF of {@code replayed}: its run and generation, e.g.
     * "seed4-generation-12.gif", or for a genome from a file its caption's words, e.g.
     * "tumbler-best-0.gif".
     */
    static String gifName(Replayable replayed) {
        String name = replayed.run() != null && !replayed.run().name().isEmpty()
                ? replayed.run().name() + "-generation-" + replayed.generation()
                : replayed.caption().replaceAll("\\.txt\\b", "");
        String plain = name.replaceAll("[^A-Za-z0-9._-]+", "-").replaceAll("^-+|-+$", "");
        return (plain.isEmpty() ? "replay" : plain) + ".gif";
    }

    /** {@code options} at the top of a panel, so a tall file chooser does not stretch them. */
    private static javax.swing.JComponent wrapTop(javax.swing.JComponent options) {
        javax.swing.JPanel top = new javax.swing.JPanel(new java.awt.BorderLayout());
        top.add(options, java.awt.BorderLayout.NORTH);
        return top;
    }

    void recordGif() {
        Replayable replayed = model.replayed();
        if (replayed == null) {
            return;
        }
        javax.swing.JComboBox<String> size = new javax.swing.JComboBox<>(GIF_SIZES);
        size.setName("gif size");
        String alone = "the " + replayed.config().blueprint().body().singular() + " alone";
        javax.swing.JComboBox<String> show = new javax.swing.JComboBox<>(new String[] {alone, "its whole generation"});
        show.setName("gif shows");
        Optional<Generation> generation = model.replayedGeneration() < 0 ? Optional.empty()
                : model.generation(model.replayedGeneration());
        show.setEnabled(generation.isPresent());
        // What the window shows is offered first.
        show.setSelectedIndex(generation.isPresent() && model.shows(View.WHOLE_GENERATION) ? 1 : 0);
        javax.swing.JCheckBox brain = new javax.swing.JCheckBox("with its brain", model.shows(View.BRAIN));
        javax.swing.JCheckBox debug = new javax.swing.JCheckBox("with debug drawing", model.shows(View.DEBUG));
        debug.setName("gif debug");
        brain.setName("gif brain");
        javax.swing.JPanel options = new javax.swing.JPanel(new java.awt.GridLayout(0, 1, 0, 2));
        options.setBorder(javax.swing.BorderFactory.createTitledBorder("GIF"));
        options.add(new javax.swing.JLabel("Size"));
        options.add(size);
        options.add(new javax.swing.JLabel("Shows"));
        options.add(show);
        options.add(brain);
        options.add(debug);
        Optional<Path> chosen = dialogs.save("Record the replay as a GIF",
                new FileNameExtensionFilter("GIF animations (*.gif)", "gif"), ".gif", null, gifName(replayed),
                wrapTop(options));
        if (chosen.isEmpty()) {
            return;
        }
        Path file = chosen.get();
        // Fresh tracks, simulated on the file-worker thread: those the replay shows belong to the replay thread.
        List<ReplayTrack> others = new java.util.ArrayList<>();
        if (show.getSelectedIndex() == 1 && generation.isPresent()) {
            List<Individual> individuals = generation.get().individuals();
            for (int i = 0; i < individuals.size(); i++) {
                if (i != generation.get().bestIndex()) {
                    others.add(new Replayable("", null, -1, individuals.get(i).genome(), individuals.get(i).fitness(),
                            replayed.config()).track());
                }
            }
        }
        ReplayGif.Options gif = new ReplayGif.Options(size.getSelectedIndex() + 1, others,
                brain.isSelected() ? net.geneticreanimation.render.NodeRoles.of(replayed.config().blueprint()) : null,
                debug.isSelected());
        model.setMessage("Recording " + file + (others.isEmpty() ? "" : ", simulating its generation") + " ...");
        background.submit(() -> {
            String message;
            try {
                OutputFiles.check("", file, List.of());
                int frames = ReplayGif.write(replayed.track(), gif, file);
                message = "Recorded " + file + " (" + frames + " frames).";
            } catch (OutputFiles.Refused e) {
                message = "Cannot record: " + e.getMessage();
            } catch (IOException e) {
                message = "Cannot record " + file + ": " + e.getMessage();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
            String shown = message;
            SwingUtilities.invokeLater(() -> model.setMessage(shown));
        });
    }

}
