package net.geneticreanimation.gui;

import net.geneticreanimation.evolution.Generation;

/**
 * Whether the running evolution keeps its animals' lives for the window to replay: one pure
 * decision ({@link #worthKeeping}), made again whenever what it depends on changes (this
 * listener of the model hears of it first). Keeping every generation costs evolution some of
 * its rate (measured in docs/history/performance.md), though at 1x a replay lasts as long as
 * dozens of generations take to evolve and shows only one of them; so lives are kept only when
 * they will soon be shown. An animal whose life was not kept (its generation came sooner or later
 * than foreseen) is simulated again for its replay, at the cost of one evaluation. Confined to
 * the Event Dispatch Thread.
 */
final class LifeKeeping implements ModelListener {
    /** How many generations' time before the replay ends the running evolution starts keeping lives. */
    static final double GENERATIONS_AHEAD = 3;

    private final ReplaySelection selection;
    private final ReplayPlayer player;
    private final RunSession session;

    LifeKeeping(ReplaySelection selection, ReplayPlayer player, RunSession session) {
        this.selection = selection;
        this.player = player;
        this.session = session;
    }

    /**
     * Keep lives only while the whole generation is shown and the newest generation followed,
     * and the replay will end within about {@link #GENERATIONS_AHEAD} generations' time (or no
     * generation's rate is known yet, the time infinite): then the generation it turns to next
     * is kept as it is evaluated.
     *
     * @param replaySecondsLeft     how long the replay shown has to run, in seconds (infinite while paused)
     * @param secondsPerGeneration  how long a generation takes at the latest rate (infinite before the first)
     */
    static boolean worthKeeping(boolean followingTheWholeGeneration, double replaySecondsLeft,
                                double secondsPerGeneration) {
        return followingTheWholeGeneration && replaySecondsLeft <= GENERATIONS_AHEAD * secondsPerGeneration;
    }

    private void decide() {
        session.history().keepLives(worthKeeping(selection.followsTheWholeGeneration(), player.secondsLeft(),
                session.counts().secondsPerGeneration()));
    }

    @Override
    public void runStateChanged() {
        decide();
    }

    @Override
    public void generationAdded(Generation generation) {
        decide();
    }

    @Override
    public void replayedChanged() {
        decide();
    }

    @Override
    public void viewsChanged() {
        decide();
    }

    @Override
    public void followChanged() {
        decide();
    }
}
