package net.geneticreanimation.gui;

import net.geneticreanimation.evolution.Generation;

/**
 * Hears of the window's model, one method per kind of change, on the Event Dispatch Thread: a
 * view overrides what it draws from. The model's parts ({@link RunSession}, {@link
 * ReplaySelection}) tell their changes through one of these ({@link ModelListeners}), so they
 * depend on this and not on the {@link ViewerModel} that composes them.
 */
interface ModelListener {
    /** The run shown is another one, or its history was replaced: redraw list and chart. */
    default void historyShown() {
    }

    /** {@code generation} was added at the end of the run shown's generations. */
    default void generationAdded(Generation generation) {
    }

    /** Something else is replayed, or nothing. */
    default void replayedChanged() {
    }

    /** The run's state changed: started, paused, continued, ended, watched. */
    default void runStateChanged() {
    }

    /** The running generation's progress. */
    default void progressed() {
    }

    /** The status line's text. */
    default void statusChanged() {
    }

    /** Whether the newest generation is followed. */
    default void followChanged() {
    }

    /** The starting population chosen for the next run. */
    default void startPopulationChanged() {
    }

    /** Which optional views are shown. */
    default void viewsChanged() {
    }

    /** A problem the user must hear of: a dialog, or the end of a scripted run. */
    default void problem(String title, String message) {
    }

    /** A run evolved here ended; {@code problem} is null unless it failed. */
    default void runEnded(Generation last, String problem) {
    }
}
