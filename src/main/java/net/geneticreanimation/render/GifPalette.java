package net.geneticreanimation.render;

import java.awt.Color;
import java.awt.image.BufferedImage;
import java.awt.image.IndexColorModel;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;

/**
 * A fixed palette of at most 256 colours for the world view's pictures: its handful of
 * colours and the anti-aliasing blends between the pairs that meet on screen. Mapping a
 * picture to it is a table look-up per pixel, so the GIF encoder gets indexed images and
 * need not build a palette for every frame (which took most of a recording's time), and
 * consecutive frames share one palette. Immutable and thread-safe.
 */
final class GifPalette {
    private static final int BLEND_STEPS = 12;
    private static final int LEVELS = 32;

    private final IndexColorModel model;
    /** Palette index of each colour with 5 bits per channel. */
    private final byte[] nearest = new byte[LEVELS * LEVELS * LEVELS];
    /** The palette's own colours, which must map to themselves exactly. */
    private final Map<Integer, Byte> exact = new HashMap<>();

    /** A palette holding {@code colours} and the blends of each pair in {@code pairs} (as colours, two by two). */
    GifPalette(Color[] colours, Color[] pairs) {
        this(colours, pairs, BLEND_STEPS, false);
    }

    /** The index no picture's colour maps to, for pixels a frame leaves as the one before; -1 if none. */
    private final int transparent;

    /**
     * As {@link #GifPalette(Color[], Color[])}, with {@code blendSteps} - 1 blends per pair, and
     * with {@code reserve} one index more that no colour maps to ({@link #transparent()}).
     */
    private GifPalette(Color[] colours, Color[] pairs, int blendSteps, boolean reserve) {
        Set<Integer> rgb = new LinkedHashSet<>();
        for (Color c : colours) {
            rgb.add(c.getRGB() & 0xFFFFFF);
        }
        for (int i = 0; i + 1 < pairs.length; i += 2) {
            for (int step = 1; step < blendSteps; step++) {
                rgb.add(blend(pairs[i], pairs[i + 1], step / (double) blendSteps));
            }
        }
        if (rgb.size() + (reserve ? 1 : 0) > 256) {
            throw new IllegalArgumentException("a GIF palette holds 256 colours, these make " + rgb.size());
        }
        int[] colourEntries = rgb.stream().mapToInt(Integer::intValue).toArray();
        int[] entries = java.util.Arrays.copyOf(colourEntries, colourEntries.length + (reserve ? 1 : 0));
        transparent = reserve ? colourEntries.length : -1;
        byte[] r = new byte[entries.length];
        byte[] g = new byte[entries.length];
        byte[] b = new byte[entries.length];
        for (int i = 0; i < entries.length; i++) {
            r[i] = (byte) (entries[i] >> 16);
            g[i] = (byte) (entries[i] >> 8);
            b[i] = (byte) entries[i];
        }
        model = new IndexColorModel(8, entries.length, r, g, b);
        for (int i = 0; i < colourEntries.length; i++) {
            exact.put(colourEntries[i], (byte) i);
        }
        for (int key = 0; key < nearest.length; key++) {
            nearest[key] = (byte) closest(colourEntries, key);
        }
    }

    /** The palette of {@link WorldPainter}'s pictures. */
    static GifPalette ofWorldView() {
        return new GifPalette(WORLD_COLOURS, WORLD_PAIRS);
    }

    /**
     * The palette of a world beside its brain ({@link BrainPainter}) or under debug drawing
     * ({@link DebugOverlay}): the world's colours with fewer blends, and the brain's, blue for -1
     * and negative weights included, and the overlay's, with the blends of each towards the
     * background and the neutral dark.
     */
    static GifPalette ofWorldAndBrain() {
        Color back = BrainPainter.BACKGROUND;
        Color neutral = BrainPainter.NEUTRAL;
        Color negative = BrainPainter.NEGATIVE;
        Color positive = BrainPainter.POSITIVE;
        Color needle = BrainPainter.NEEDLE;
        Color label = BrainPainter.LABEL;
        Color[] colours = java.util.stream.Stream.of(java.util.Arrays.stream(WORLD_COLOURS),
                java.util.stream.Stream.of(neutral, negative, positive, needle, label),
                java.util.Arrays.stream(DebugOverlay.COLOURS)).flatMap(c -> c).toArray(Color[]::new);
        Color[] brain = {neutral, negative, neutral, positive, back, negative, back, positive, back, label,
            back, needle, neutral, needle, negative, needle, positive, needle,
            // The debug overlay's colours over the sky.
            back, DebugOverlay.PATH, back, DebugOverlay.CENTRE, back, DebugOverlay.ANCHOR, back, DebugOverlay.CONTACT};
        Color[] pairs = java.util.stream.Stream.concat(java.util.Arrays.stream(WORLD_PAIRS),
                java.util.stream.Stream.of(brain)).toArray(Color[]::new);
        return new GifPalette(colours, pairs, 6, true);
    }

    private static final Color[] WORLD_COLOURS = worldColours();
    private static final Color[] WORLD_PAIRS = worldPairs();

    private static Color[] worldColours() {
        return new Color[] {WorldPainter.BACKGROUND, WorldPainter.GROUND_FILL, WorldPainter.GROUND_OUTLINE,
            WorldPainter.WORM_FILL, WorldPainter.WORM_OUTLINE, WorldPainter.TEXT, WorldPainter.JOINT,
            WorldPainter.MUSCLE_RELAXED, WorldPainter.MUSCLE_CONTRACTED, WorldPainter.BRISTLE};
    }

    private static Color[] worldPairs() {
        Color background = WorldPainter.BACKGROUND;
        Color groundFill = WorldPainter.GROUND_FILL;
        Color groundLine = WorldPainter.GROUND_OUTLINE;
        Color bodyFill = WorldPainter.WORM_FILL;
        Color bodyLine = WorldPainter.WORM_OUTLINE;
        Color text = WorldPainter.TEXT;
        Color joint = WorldPainter.JOINT;
        Color scaleOnGround = over(WorldPainter.SCALE, groundFill);
        Color scaleOnSky = over(WorldPainter.SCALE, background);
        Color relaxed = WorldPainter.MUSCLE_RELAXED;
        Color contracted = WorldPainter.MUSCLE_CONTRACTED;
        Color bristle = WorldPainter.BRISTLE;
        return new Color[] {background, bodyLine, background, bodyFill, bodyFill, bodyLine, background, text,
                        groundFill, groundLine, background, groundLine, groundFill, scaleOnGround,
                        background, scaleOnSky, groundFill, bodyLine, groundLine, bodyLine, groundFill, bodyFill,
                        groundLine, bodyFill, groundFill, text, bodyFill, text,
                        joint, bodyFill, joint, background, joint, groundFill, joint, bodyLine,
                        // The muscles' range of contraction, and the bristles on the sky and the ground.
                        relaxed, contracted, bristle, background, bristle, groundFill};
    }

    /** {@code image}, an RGB picture, as an indexed picture in this palette. */
    BufferedImage index(BufferedImage image) {
        int width = image.getWidth();
        int height = image.getHeight();
        BufferedImage indexed = new BufferedImage(width, height, BufferedImage.TYPE_BYTE_INDEXED, model);
        int[] row = new int[width];
        byte[] out = new byte[width];
        int previous = -1;
        byte previousIndex = 0;
        for (int y = 0; y < height; y++) {
            image.getRGB(0, y, width, 1, row, 0, width);
            for (int x = 0; x < width; x++) {
                int c = row[x] & 0xFFFFFF;
                if (c != previous) {
                    // Most pixels repeat their neighbour's colour: look up only where it changes.
                    Byte own = exact.get(c);
                    previousIndex = own != null ? own
                            : nearest[(c >> 19 & 0x1F) << 10 | (c >> 11 & 0x1F) << 5 | (c >> 3 & 0x1F)];
                    previous = c;
                }
                out[x] = previousIndex;
            }
            indexed.getRaster().setDataElements(0, y, width, 1, out);
        }
        return indexed;
    }

    int size() {
        return model.getMapSize();
    }

    /** The index no colour maps to, which a GIF may declare transparent; -1 if this palette has none. */
    int transparent() {
        return transparent;
    }

    /**
     * {@code frame}, indexed in this palette, with every pixel that is as in {@code previous}
     * (the frame before, indexed) set to {@link #transparent()}: a GIF that shows frames over
     * each other draws the same picture, and long runs of one index compress far better.
     */
    BufferedImage unchangedTransparent(BufferedImage frame, BufferedImage previous) {
        int width = frame.getWidth();
        BufferedImage out = new BufferedImage(width, frame.getHeight(), BufferedImage.TYPE_BYTE_INDEXED, model);
        byte[] now = new byte[width];
        byte[] before = new byte[width];
        for (int y = 0; y < frame.getHeight(); y++) {
            frame.getRaster().getDataElements(0, y, width, 1, now);
            previous.getRaster().getDataElements(0, y, width, 1, before);
            for (int x = 0; x < width; x++) {
                if (now[x] == before[x]) {
                    before[x] = (byte) transparent;
                } else {
                    before[x] = now[x];
                }
            }
            out.getRaster().setDataElements(0, y, width, 1, before);
        }
        return out;
    }

    private static int closest(int[] entries, int key) {
        int r = ((key >> 10) & 0x1F) * 255 / 31;
        int g = ((key >> 5) & 0x1F) * 255 / 31;
        int b = (key & 0x1F) * 255 / 31;
        int best = 0;
        int bestDistance = Integer.MAX_VALUE;
        for (int i = 0; i < entries.length; i++) {
            int dr = (entries[i] >> 16 & 0xFF) - r;
            int dg = (entries[i] >> 8 & 0xFF) - g;
            int db = (entries[i] & 0xFF) - b;
            int distance = dr * dr + dg * dg + db * db;
            if (distance < bestDistance) {
                bestDistance = distance;
                best = i;
            }
        }
        return best;
    }

    private static int blend(Color from, Color to, double t) {
        return Palette.mix(from, to, t).getRGB() & 0xFFFFFF;
    }

    /** A translucent colour drawn over an opaque one. */
    private static Color over(Color top, Color below) {
        return new Color(blend(below, new Color(top.getRGB() & 0xFFFFFF), top.getAlpha() / 255.0));
    }
}
