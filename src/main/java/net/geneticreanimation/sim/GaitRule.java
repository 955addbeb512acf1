package net.geneticreanimation.sim;

import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.function.Predicate;

/**
 * The gaits, each one rule over the {@link GaitMeasure}s of a life. The constants are in the order
 * reports list the gaits ({@link Gait#NAMES}); a life's gait is that of the first rule by {@link
 * #precedence} that holds, every earlier one having failed; a rule {@link #leggedOnly} is tried
 * only for a body with {@linkplain Gait#feet feet}. A new gait is one constant here. The thresholds
 * are {@link Gait}'s.
 */
public enum GaitRule {
    /** Turned over at least {@link Gait#ROLLING_TURNS} times either way. */
    ROLLING("rolling", 20, false, Gait::rolls),
    /** Rolling, with a jump after the start lifting the whole body {@link Gait#HOP_HEIGHT_PX}. */
    HOP_ROLLING("hop-rolling", 10, false,
            gait -> gait.rolls() && gait.settledHighestJumpPx() >= Gait.HOP_HEIGHT_PX),
    /**
     * Its torso up for {@link Gait#TORSO_UP_SHARE} of the settled steps, at least {@link
     * Gait#STEPPING_FEET} {@linkplain Gait#steppingFeet stepping feet}, and some of them on the
     * ground while others are off for {@link Gait#ALTERNATING_SHARE} of them.
     */
    WALKING("walking", 50, true, gait -> {
        int stepping = 0;
        for (boolean foot : gait.steppingFeet()) {
            stepping += foot ? 1 : 0;
        }
        return gait.settledTorsoUpShare() >= Gait.TORSO_UP_SHARE && stepping >= Gait.STEPPING_FEET
                && gait.settledAlternatingShare() >= Gait.ALTERNATING_SHARE;
    }),
    /** In the air for {@link Gait#HOPPING_AIRBORNE_SHARE} of the settled steps, taking off {@link Gait#REPEATEDLY} times. */
    HOPPING("hopping", 40, true, gait -> gait.settledTakeOffs() >= Gait.REPEATEDLY
            && gait.settledAirborneShare() >= Gait.HOPPING_AIRBORNE_SHARE),
    /**
     * Joints that change length, the gaps' lengths swinging at least {@link
     * Gait#PERISTALTIC_SWING_PX} in a wave running the whole body.
     */
    PERISTALTIC("peristaltic", 60, false, gait -> gait.lengthsChange()
            && gait.settledLengthSwingPx() >= Gait.PERISTALTIC_SWING_PX && gait.lengthWaveTravels()),
    /** Travelled its own length forward some other way (a legged body shuffling or dragging itself along). */
    CRAWLING("crawling", 70, false, gait -> true),
    /** Did not travel its own length forward: spasmodic or stuck. */
    TWITCHING("twitching", 30, false, gait -> gait.distancePx() < gait.body().lengthPx());

    /** The rules in the order they are tried. */
    static final List<GaitRule> BY_PRECEDENCE = Arrays.stream(values())
            .sorted(Comparator.comparingInt(GaitRule::precedence)).toList();

    private final String gait;
    private final int precedence;
    private final boolean leggedOnly;
    private final Predicate<Gait> holds;

    GaitRule(String gait, int precedence, boolean leggedOnly, Predicate<Gait> holds) {
        this.gait = gait;
        this.precedence = precedence;
        this.leggedOnly = leggedOnly;
        this.holds = holds;
    }

    /** The gait's name, as reports show it. */
    public String gait() {
        return gait;
    }

    /** Where it is tried: lower first. */
    public int precedence() {
        return precedence;
    }

    /** Whether only a body with feet can have it. */
    public boolean leggedOnly() {
        return leggedOnly;
    }

    /** Whether {@code gait}'s measures meet it, every rule tried before having failed. */
    boolean holds(Gait gait) {
        return (!leggedOnly || gait.legged()) && holds.test(gait);
    }

    /** The gait of the first rule that holds. */
    static String name(Gait gait) {
        for (GaitRule rule : BY_PRECEDENCE) {
            if (rule.holds(gait)) {
                return rule.gait;
            }
        }
        throw new IllegalStateException("no gait rule holds; crawling always does");
    }
}
