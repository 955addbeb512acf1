package net.geneticreanimation.render;

import java.awt.Color;

/**
 * The colours the program draws with, shared by the window and the pictures made without one
 * (charts written by {@code plot} and {@code experiment --report}), so both look the same.
 */
public final class Palette {
    /** Behind the world and around every chart. */
    public static final Color BACKGROUND = new Color(19, 21, 28);
    /** Inside a chart's axes. */
    public static final Color PLOT_BACKGROUND = new Color(27, 30, 40);
    public static final Color GRID = new Color(70, 74, 88);
    public static final Color LABEL = new Color(200, 202, 212);
    public static final Color MAX = new Color(120, 219, 80);
    public static final Color MEAN = new Color(235, 190, 80);
    public static final Color MIN = new Color(225, 95, 95);
    public static final Color FAILED = new Color(150, 150, 175);
    /** A generation's spread of fitness, behind its lines. */
    public static final Color BAND = new Color(140, 170, 235);

    /**
     * Distinct colours for series that stand for different things of the same kind (runs of an
     * overlay, arms of an experiment), in order; they repeat after the last.
     */
    private static final Color[] SERIES = {
            new Color(120, 219, 80), new Color(90, 160, 240), new Color(235, 190, 80), new Color(225, 95, 95),
            new Color(190, 120, 230), new Color(80, 210, 200), new Color(240, 140, 60), new Color(200, 200, 210),
            new Color(150, 110, 80), new Color(240, 120, 180)};

    private Palette() {
    }

    /** The colour {@code t} of the way from {@code from} (0) to {@code to} (1), each channel rounded. */
    public static Color mix(Color from, Color to, double t) {
        return new Color((int) Math.round(from.getRed() + (to.getRed() - from.getRed()) * t),
                (int) Math.round(from.getGreen() + (to.getGreen() - from.getGreen()) * t),
                (int) Math.round(from.getBlue() + (to.getBlue() - from.getBlue()) * t));
    }

    /** The colour of the {@code index}-th series (0-based). */
    public static Color series(int index) {
        return SERIES[Math.floorMod(index, SERIES.length)];
    }
}
