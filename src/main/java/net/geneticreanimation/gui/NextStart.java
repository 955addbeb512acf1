package net.geneticreanimation.gui;

import java.util.Optional;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;

/**
 * The next run's start: the population chosen for it from a file, if any, until a run starts
 * or continues (which takes it, or drops it). Confined to the Event Dispatch Thread.
 */
final class NextStart {
    private final ModelListener listeners;
    private final Consumer<StatusLine.Message> news;
    private final BooleanSupplier busy;
    private StartPopulation chosen;

    /** @param busy whether a run goes, when the start may not change */
    NextStart(ModelListener listeners, Consumer<StatusLine.Message> news, BooleanSupplier busy) {
        this.listeners = listeners;
        this.news = news;
        this.busy = busy;
    }

    /** Chooses the population the next run starts from; refused while a run goes. */
    void choose(StartPopulation population) {
        if (busy.getAsBoolean()) {
            listeners.problem("Cannot change the start", "a run is going; stop it first");
            return;
        }
        chosen = population;
        listeners.startPopulationChanged();
        news.accept(StatusLine.note("The next run starts from " + population.file() + " ("
                + population.genomes().size() + " individuals). Press F5 to start."));
    }

    /** The population chosen, now given up to the run that starts (null: none, the run starts from its seed). */
    StartPopulation take() {
        StartPopulation taken = chosen;
        chosen = null;
        listeners.startPopulationChanged();
        return taken;
    }

    Optional<StartPopulation> chosen() {
        return Optional.ofNullable(chosen);
    }
}
