package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import javax.swing.BorderFactory;
import javax.swing.JPanel;
import net.geneticreanimation.evolution.Generation;
import org.jfree.chart.ChartPanel;

/**
 * The {@link FitnessChart} of the run the {@link ViewerModel} shows, kept up to date from the
 * model's events; a click replays the nearest generation's best. While the pointer moves over
 * the chart ({@link PointerHold}), new generations wait (the chart neither grows nor rescales) and the model does
 * not follow the newest generation, so what the tooltip names is what a click replays.
 * Confined to the Event Dispatch Thread.
 */
final class ChartView extends JPanel {
    private final ViewerModel model;
    private final FitnessChart chart = new FitnessChart();

    ChartView(ViewerModel model) {
        super(new BorderLayout());
        this.model = model;
        ChartPanel panel = chart.component(model::chooseGeneration);
        PointerHold.on(panel, held -> {
            chart.hold(held);
            model.setHeld(held);
        });
        add(panel, BorderLayout.CENTER);
        setBorder(BorderFactory.createEmptyBorder(2, 2, 2, 2));
        model.addListener(new ModelListener() {
            @Override
            public void historyShown() {
                showHistory();
            }

            @Override
            public void generationAdded(Generation generation) {
                chart.add(generation);
            }

            @Override
            public void replayedChanged() {
                select();
            }

            @Override
            public void runStateChanged() {
                if (!model.busy()) {
                    chart.flush();
                }
            }
        });
    }

    private void showHistory() {
        chart.clear(model.runConfig() == null ? 1 : model.runConfig().ga().populationSize());
        chart.unit(model.runConfig() == null ? "px" : model.runConfig().physics().task().unit());
        for (Generation generation : model.generations()) {
            chart.add(generation);
        }
        chart.flush();
        select();
    }

    private void select() {
        int replayed = model.replayedGeneration();
        chart.select(model.indexOf(replayed) < 0 ? -1 : replayed);
    }

    FitnessChart chart() {
        return chart;
    }
}
