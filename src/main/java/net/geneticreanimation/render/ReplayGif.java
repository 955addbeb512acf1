package net.geneticreanimation.render;

import net.geneticreanimation.evolution.Genome;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.AtomicFiles;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * Records a replay to an animated GIF that loops, at the viewer's 1x pace: the original
 * showed 8 physics steps per frame at 60 frames/s (480 steps/s), and a GIF here shows
 * {@link #STEPS_PER_FRAME} steps per frame for {@link #DELAY_CENTISECONDS} cs, which is the
 * same 480 steps/s with a third of the frames, so a whole life of 4000 steps is 168 frames and
 * a few hundred kilobytes. It shows the world at the original's size, one image pixel per
 * original pixel, 480 x 160 of it, unless {@link Options} ask for it larger (2 or 3 image pixels
 * per original pixel), with the rest of its generation, or with its brain beside it (a square
 * as tall as the world, at least {@link #MIN_BRAIN_PX}, in a palette that holds its blues). The last
 * frame (the final and recorded fitness) is always shown. Needs no display. Stateless and
 * thread-safe.
 */
public final class ReplayGif {
    /**
     * What a GIF shows, and how large. Immutable.
     *
     * @param scale  image pixels per original pixel: 1 (480 x 160), 2 (960 x 320) or 3 (1440 x 480)
     * @param others the rest of the generation, drawn translucent beside the animal; empty for the animal alone
     * @param brain  the roles of the brain's nodes, to draw it beside the world; null for no brain
     * @param debug  whether to draw {@link DebugOverlay} over the world
     */
    public record Options(int scale, java.util.List<ReplayTrack> others, NodeRoles brain, boolean debug) {
        /** The animal alone at the original's size. */
        public static final Options ORIGINAL = new Options(1, java.util.List.of(), null);

        public Options {
            if (scale < 1 || scale > 3) {
                throw new IllegalArgumentException("a GIF's scale is 1, 2 or 3, was " + scale);
            }
            others = java.util.List.copyOf(others);
        }

        /** Without debug drawing. */
        public Options(int scale, java.util.List<ReplayTrack> others, NodeRoles brain) {
            this(scale, others, brain, false);
        }

        /** The picture's width: the world's, and the brain's square beside it if shown. */
        public int width() {
            return WIDTH * scale + brainSide();
        }

        /** The world's height, or the brain's square's if taller. */
        public int height() {
            return Math.max(HEIGHT * scale, brainSide());
        }

        /**
         * The side of the brain's square: as tall as the world, and never less than {@link
         * #MIN_BRAIN_PX}, where its header, ring and legend fit (below a world less tall, the
         * ground goes on); 0 without the brain.
         */
        public int brainSide() {
            return brain == null ? 0 : Math.max(HEIGHT * scale, MIN_BRAIN_PX);
        }
    }

    public static final int STEPS_PER_FRAME = 24;
    public static final int DELAY_CENTISECONDS = 5;
    public static final int WIDTH = 480;
    public static final int HEIGHT = 160;
    /** The smallest brain a GIF draws, px: its legend's lines and a ring a node's label fits beside. */
    public static final int MIN_BRAIN_PX = 240;
    /** A GIF's brain is not pointed at: its header says no more than what it is. */
    static final String BRAIN_HEADER = "brain";
    /** The GIF shows 160 px of the world's height at full size: the animal as large as the worm in the original window. */
    static final double VIEW_HEIGHT_PX = HEIGHT;

    private ReplayGif() {
    }

    /**
     * Writes {@code track} to {@code file} atomically, first simulating it on the calling thread
     * unless it is complete. A track another thread is simulating must not be given.
     *
     * @return the number of frames written
     */
    public static int write(ReplayTrack track, Path file) throws IOException, InterruptedException {
        return write(track, Options.ORIGINAL, file);
    }

    /**
     * As {@link #write(ReplayTrack, Path)}, as {@code options} say; the other animals are simulated
     * too unless complete (so none may be simulating on another thread either).
     */
    public static int write(ReplayTrack track, Options options, Path file) throws IOException, InterruptedException {
        if (!track.complete()) {
            track.simulate();
        }
        for (ReplayTrack other : options.others()) {
            if (!other.complete()) {
                other.simulate();
            }
        }
        byte[] gif = encode(track, options);
        AtomicFiles.write(file, gif);
        return frameCount(track.lastStep());
    }

    /** The GIF of a simulated track. */
    static byte[] encode(ReplayTrack track) throws IOException {
        return encode(track, Options.ORIGINAL);
    }

    /**
     * The world's height a GIF shows: {@link #VIEW_HEIGHT_PX}, or more for a body too tall or too
     * long for it, so that the whole body at its start fits, with the ground below and room above.
     */
    static double viewHeightPx(BodyDefinition body) {
        double top = Double.POSITIVE_INFINITY;
        for (BodyDefinition.Part part : body.parts()) {
            top = Math.min(top, part.yPx() - part.halfExtentY());
        }
        double tall = BodyDefinition.lowestPx(body.parts()) - top + WorldPainter.GROUND_SHOWN_PX + ROOM_ABOVE_PX;
        double wide = body.lengthPx() * ROOM_AROUND * HEIGHT / WIDTH;
        return Math.max(VIEW_HEIGHT_PX, Math.max(tall, wide));
    }

    /** Room above a body's top, px, and the share of the width a body's length may take at most. */
    private static final double ROOM_ABOVE_PX = 30;
    private static final double ROOM_AROUND = 1.25;

    static byte[] encode(ReplayTrack track, Options options) throws IOException {
        return encode(track, options, true);
    }

    /** As {@link #encode(ReplayTrack, Options)}; without {@code overPrevious} every frame is drawn whole. */
    static byte[] encode(ReplayTrack track, Options options, boolean overPrevious) throws IOException {
        WorldPainter painter = new WorldPainter(viewHeightPx(track.frame(0).body()));
        BrainPainter brain = new BrainPainter();
        GifPalette palette = options.brain() == null && !options.debug() ? GifPalette.ofWorldView()
                : GifPalette.ofWorldAndBrain();
        TrackedPath path = new TrackedPath();
        BufferedImage previous = null;
        int worldWidth = WIDTH * options.scale();
        int worldHeight = HEIGHT * options.scale();
        int height = options.height();
        int side = options.brainSide();
        BufferedImage image = new BufferedImage(options.width(), height, BufferedImage.TYPE_INT_RGB);
        java.util.List<ReplayFrame> others = new java.util.ArrayList<>(options.others().size());
        try (GifWriter gif = new GifWriter(DELAY_CENTISECONDS)) {
            int last = track.lastStep();
            Genome weights = track.brainWeights();
            for (int step = 0; ; step = Math.min(step + STEPS_PER_FRAME, last)) {
                others.clear();
                for (ReplayTrack other : options.others()) {
                    others.add(other.frame(Math.min(step, other.lastStep())));
                }
                Graphics2D g = image.createGraphics();
                ReplayFrame frame = track.frame(step);
                painter.paint(g, worldWidth, worldHeight, frame, others);
                if (options.debug()) {
                    DebugOverlay.paint(g, painter, worldWidth, worldHeight, frame, 0, 0, path.upTo(track, step));
                }
                if (height > worldHeight) {
                    g.setColor(WorldPainter.GROUND_FILL);
                    g.fillRect(0, worldHeight, worldWidth, height - worldHeight);
                }
                if (options.brain() != null) {
                    Graphics2D beside = (Graphics2D) g.create(worldWidth, 0, side, side);
                    brain.paintWeights(beside, side, side, weights, BRAIN_HEADER);
                    brain.paintState(beside, side, side, weights, frame.brain(), options.brain());
                    beside.dispose();
                }
                g.dispose();
                BufferedImage indexed = palette.index(image);
                if (overPrevious && previous != null && palette.transparent() >= 0) {
                    // Only what changed is drawn over the frame before: the brain's weights stay put.
                    gif.add(palette.unchangedTransparent(indexed, previous), palette.transparent());
                } else {
                    gif.add(indexed);
                }
                previous = indexed;
                if (step == last) {
                    break;
                }
            }
            return gif.toBytes();
        }
    }

    /** Frames of a GIF of a replay whose last step is {@code lastStep}: every 24th step and the last. */
    public static int frameCount(int lastStep) {
        return (lastStep + STEPS_PER_FRAME - 1) / STEPS_PER_FRAME + 1;
    }
}
