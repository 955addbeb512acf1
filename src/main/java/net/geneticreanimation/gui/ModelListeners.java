package net.geneticreanimation.gui;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import net.geneticreanimation.evolution.Generation;

/**
 * Every {@link ModelListener} of the model, told in the order they were added; one added while
 * a change is told hears the next. Confined to the Event Dispatch Thread.
 */
final class ModelListeners implements ModelListener {
    private final List<ModelListener> listeners = new ArrayList<>();

    void add(ModelListener listener) {
        listeners.add(listener);
    }

    private void tell(Consumer<ModelListener> change) {
        List.copyOf(listeners).forEach(change);
    }

    @Override
    public void historyShown() {
        tell(ModelListener::historyShown);
    }

    @Override
    public void generationAdded(Generation generation) {
        tell(l -> l.generationAdded(generation));
    }

    @Override
    public void replayedChanged() {
        tell(ModelListener::replayedChanged);
    }

    @Override
    public void runStateChanged() {
        tell(ModelListener::runStateChanged);
    }

    @Override
    public void progressed() {
        tell(ModelListener::progressed);
    }

    @Override
    public void statusChanged() {
        tell(ModelListener::statusChanged);
    }

    @Override
    public void followChanged() {
        tell(ModelListener::followChanged);
    }

    @Override
    public void startPopulationChanged() {
        tell(ModelListener::startPopulationChanged);
    }

    @Override
    public void viewsChanged() {
        tell(ModelListener::viewsChanged);
    }

    @Override
    public void problem(String title, String message) {
        tell(l -> l.problem(title, message));
    }

    @Override
    public void runEnded(Generation last, String problem) {
        tell(l -> l.runEnded(last, problem));
    }
}
