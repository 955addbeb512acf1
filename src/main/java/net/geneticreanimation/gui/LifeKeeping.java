package net.geneticreanimation.gui;

/**
 * Whether the running evolution keeps its worms' lives for the window to replay: one pure
 * decision, made again whenever what it depends on changes. Keeping every generation costs
 * evolution some of its rate (measured in docs/history/performance.md), though at 1x a replay lasts as
 * long as dozens of generations take to evolve and shows only one of them; so lives are kept
 * only when they will soon be shown. A worm whose life was not kept (its generation came sooner
 * or later than foreseen) is simulated again for its replay, at the cost of one evaluation.
 * Stateless.
 */
final class LifeKeeping {
    /** How many generations' time before the replay ends the running evolution starts keeping lives. */
    static final double GENERATIONS_AHEAD = 3;

    private LifeKeeping() {
    }

    /**
     * Keep lives only while the whole generation is shown, the newest generation is followed
     * and the replay will end within about {@link #GENERATIONS_AHEAD} generations' time (or no
     * generation's rate is known yet): then the generation it turns to next is kept as it is
     * evaluated.
     *
     * @param replaySecondsLeft how long the replay shown has to run, in seconds (infinite while paused)
     * @param evaluations       how many worms a generation evaluates
     * @param evaluationsPerSecond the latest generation's rate, or 0 before the first
     */
    static boolean worthKeeping(boolean wholeGenerationShown, boolean followsNewest, double replaySecondsLeft,
                                int evaluations, double evaluationsPerSecond) {
        if (!wholeGenerationShown || !followsNewest) {
            return false;
        }
        return evaluationsPerSecond <= 0
                || replaySecondsLeft <= GENERATIONS_AHEAD * evaluations / evaluationsPerSecond;
    }
}
