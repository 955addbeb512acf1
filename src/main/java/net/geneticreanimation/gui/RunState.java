package net.geneticreanimation.gui;

/** What the run shown is doing. */
enum RunState {
    /** Nothing runs: no run, or a run finished, stopped or opened from a folder. */
    AT_REST,
    EVOLVING,
    /** Evolving, but waiting before the next generation. */
    PAUSED,
    /** Another process writes the run; its new generations are shown as they appear. */
    WATCHED
}
