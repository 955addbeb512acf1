package net.geneticreanimation.gui;

import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Optional;
import java.util.function.Consumer;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * What the world view replays, and why: the {@link Replayable} chosen (a generation's best of
 * the run shown, or a genome from a file), whether the newest generation is followed, whether
 * the pointer holds the list still, and, with the whole generation shown, the animals replayed
 * beside it. A replay belongs to the run shown only if its {@link RunIdentity} is the shown
 * one's; when another run is shown, the replay of the one before goes at once.
 *
 * <p>Confined to one thread: the Event Dispatch Thread in the window.
 */
final class ReplaySelection implements RunSession.Follower {
    private final RunSession session;
    private final ReplayPlayer player;
    private final ModelListener listeners;
    /** Told the caption of what is replayed next. */
    private final Consumer<String> replaying;
    private final EnumSet<View> shown = EnumSet.noneOf(View.class);
    private Replayable replayed;
    /** Which individual of its generation {@link #replayed} is (an index into its individuals), or -1 for none of them. */
    private int replayedIndividual = -1;
    private boolean followNewest = true;
    private boolean held;

    ReplaySelection(RunSession session, ReplayPlayer player, ModelListener listeners, Consumer<String> replaying) {
        this.session = session;
        this.player = player;
        this.listeners = listeners;
        this.replaying = replaying;
    }

    /**
     * Another run is shown: nothing of the one before stays in the world view, and with {@code
     * follow} its newest generation is replayed at once (even under the pointer: what it
     * pointed at has gone).
     */
    @Override
    public void runShown(boolean follow) {
        replayed = null;
        player.clear();
        listeners.replayedChanged();
        if (follow != followNewest) {
            followNewest = follow;
            listeners.followChanged();
        }
        followNewest(true, true);
    }

    /**
     * A generation was added to the run shown. The first a new run evolved is shown whatever
     * plays and wherever the pointer is (the world view is empty until then); any other only if
     * the replay is idle and the pointer elsewhere.
     */
    @Override
    public void generationAdded(boolean first) {
        followNewest(first || idle(), first);
    }

    /** The replay ended: the newest generation's best comes next if followed. */
    void replayEnded() {
        followNewestIfIdle(true);
    }

    private boolean idle() {
        return player.track() == null || player.atEnd();
    }

    /** Replays the newest generation's best if following, {@code idle} and the pointer is elsewhere. */
    private void followNewestIfIdle(boolean idle) {
        followNewest(idle, false);
    }

    /** Replays the newest generation's best if following and {@code idle}; under a held pointer only if {@code evenHeld}. */
    private void followNewest(boolean idle, boolean evenHeld) {
        if (followNewest && (evenHeld || !held) && idle) {
            session.history().newest().ifPresent(newest -> {
                if (replayedGeneration() != newest.number()) {
                    replayGeneration(newest.number());
                }
            });
        }
    }

    /** The user chose generation {@code number}: replay its best, and stop following the newest. */
    void chooseGeneration(int number) {
        setFollowNewest(false);
        replayGeneration(number);
    }

    /** The user chose {@code chosen} (say from a file): replay it, and stop following the newest. */
    void replayChosen(Replayable chosen) {
        setFollowNewest(false);
        replay(chosen);
    }

    /** Replays the previous ({@code delta} −1) or next (+1) generation's best. */
    void stepGeneration(int delta) {
        List<Generation> generations = session.history().generations();
        if (generations.isEmpty()) {
            return;
        }
        int first = generations.get(0).number();
        int newest = generations.get(generations.size() - 1).number();
        int current = replayedGeneration() >= 0 ? replayedGeneration() : newest;
        chooseGeneration(Math.max(first, Math.min(current + delta, newest)));
    }

    void replayGeneration(int number) {
        session.history().generation(number).ifPresent(generation -> replay(Replayable.best(generation, session.identity(),
                session.runConfig()), generation.bestIndex()));
    }

    /**
     * The user picked individual {@code index} (its position in the generation's file) of
     * generation {@code number}: replay it, and stop following the newest.
     */
    void chooseIndividual(int number, int index) {
        session.history().generation(number).ifPresent(generation -> {
            if (index >= 0 && index < generation.individuals().size()) {
                setFollowNewest(false);
                replay(Replayable.individual(generation, index, session.identity(), session.runConfig()), index);
            }
        });
    }

    /** Replays {@code next}, which is none of a generation's individuals, from its start. */
    void replay(Replayable next) {
        replay(next, -1);
    }

    /** Replays {@code next}, individual {@code individual} of its generation (-1: none), from its start. */
    private void replay(Replayable next, int individual) {
        if (!next.canReplay()) {
            listeners.problem("Cannot replay", ReplayTrack.tooLong(next.config().lifespan(), "replay"));
            return;
        }
        replayed = next;
        replayedIndividual = ofRunShown(next) ? individual : -1;
        ReplayTrack kept = ofRunShown(next) ? session.history().keptLife(next.generation(), next.genome()) : null;
        player.play(kept != null ? kept.as(next.caption(), next.recordedFitness()) : next.track(), companionsOf(next));
        listeners.replayedChanged();
        replaying.accept(next.caption());
    }

    /** Whether {@code replayable} is a generation's of the run shown. */
    private boolean ofRunShown(Replayable replayable) {
        return replayable.generation() >= 0 && session.identity().equals(replayable.run());
    }

    /** With the whole generation shown, the replays of its other animals; else none. */
    private List<ReplayTrack> companionsOf(Replayable next) {
        if (!shown.contains(View.WHOLE_GENERATION) || !ofRunShown(next)) {
            return List.of();
        }
        Optional<Generation> generation = session.history().generation(next.generation());
        if (generation.isEmpty()) {
            return List.of();
        }
        RunConfig config = session.runConfig().inGeneration(next.generation());
        List<Individual> individuals = generation.get().individuals();
        int shownIndex = replayedIndividual >= 0 ? replayedIndividual : generation.get().bestIndex();
        List<ReplayTrack> tracks = new ArrayList<>(individuals.size() - 1);
        companionIndices.clear();
        for (int i = 0; i < individuals.size(); i++) {
            if (i != shownIndex) {
                companionIndices.add(i);
                Individual other = individuals.get(i);
                ReplayTrack kept = session.history().keptLife(next.generation(), i);
                tracks.add(kept != null ? kept : new ReplayTrack("", other.genome(), config.physics(),
                        config.blueprint(), config.lifespan(), other.fitness()));
            }
        }
        return tracks;
    }

    /** Which individual of its generation each companion replayed beside it is, in the player's order. */
    private final List<Integer> companionIndices = new ArrayList<>();

    /** Shows or hides an optional view; showing the whole generation replays the current one with it. */
    void setShown(View view, boolean show) {
        boolean changed = show ? shown.add(view) : shown.remove(view);
        if (changed) {
            listeners.viewsChanged();
            if (view == View.WHOLE_GENERATION && replayed != null && ofRunShown(replayed)) {
                replay(replayed, replayedIndividual);
            }
        }
    }

    boolean shows(View view) {
        return shown.contains(view);
    }

    void setFollowNewest(boolean follow) {
        if (follow != followNewest) {
            followNewest = follow;
            listeners.followChanged();
            followNewestIfIdle(idle());
        }
    }

    boolean followsNewest() {
        return followNewest;
    }

    /** Whether the whole generation is shown and the newest generation followed: only then may kept lives be shown. */
    boolean followsTheWholeGeneration() {
        return followNewest && shown.contains(View.WHOLE_GENERATION);
    }

    /**
     * Whether the pointer is over the generation list or the chart: while it is, following the
     * newest generation never changes what is replayed or highlighted, so nothing moves under it.
     */
    void setHeld(boolean pointerOver) {
        if (pointerOver != held) {
            held = pointerOver;
            if (!held) {
                followNewestIfIdle(idle());
            }
        }
    }

    /** What is replayed now, or null. */
    Replayable replayed() {
        return replayed;
    }

    /** Which individual of its generation is replayed (its index in the generation), or -1. */
    int replayedIndividual() {
        return replayedIndividual;
    }

    /** The individual that companion {@code k} (in the order the player was given them) is, or -1. */
    int companionIndividual(int k) {
        return k >= 0 && k < companionIndices.size() ? companionIndices.get(k) : -1;
    }

    /** The generation of the run shown that is replayed, or -1 (nothing, or a genome from elsewhere). */
    int replayedGeneration() {
        return replayed != null && ofRunShown(replayed) ? replayed.generation() : -1;
    }
}
