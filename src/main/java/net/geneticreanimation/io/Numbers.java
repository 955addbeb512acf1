package net.geneticreanimation.io;

import java.util.regex.Pattern;

/**
 * The one strict reading of numbers, in our files and on the command line alike: plain
 * decimals ({@code -12}, {@code 0.5}, {@code 1.0E-4}) only. Java's own parsers also take
 * hexadecimal, type suffixes and {@code Infinity}, which no file of ours holds, so those are
 * refused here. Thread-safe.
 */
public final class Numbers {
    private static final Pattern DECIMAL = Pattern.compile("[+-]?(?:\\d+(?:\\.\\d*)?|\\.\\d+)(?:[eE][+-]?\\d{1,4})?");
    private static final Pattern INTEGER = Pattern.compile("[+-]?\\d{1,18}");

    private Numbers() {
    }

    /** A finite decimal, or null if {@code text} is not one. */
    public static Double decimal(String text) {
        if (!DECIMAL.matcher(text).matches()) {
            return null;
        }
        double value = Double.parseDouble(text);
        return Double.isFinite(value) ? value : null;
    }

    /** A whole number of at most 18 digits, or null if {@code text} is not one. */
    public static Long integer(String text) {
        return INTEGER.matcher(text).matches() ? Long.parseLong(text) : null;
    }

    /** The UTF-8 byte order mark as read byte for byte (ISO-8859-1), which Windows editors may put first. */
    private static final String BYTE_ORDER_MARK = "\u00ef\u00bb\u00bf";

    /** {@code firstLine} without a leading UTF-8 byte order mark. */
    /** A number as the shortest text that reads back to it exactly (the body and terrain files write so). */
    static String shortest(double value) {
        if (value == Math.rint(value) && Math.abs(value) < 1e15) {
            return Long.toString((long) value);
        }
        return Double.toString(value);
    }

    static String withoutByteOrderMark(String firstLine) {
        return firstLine.startsWith(BYTE_ORDER_MARK) ? firstLine.substring(BYTE_ORDER_MARK.length()) : firstLine;
    }

    /** {@code text} cut to a printable excerpt for an error message. */
    static String excerpt(String text) {
        String shown = text.length() > 40 ? text.substring(0, 40) + "..." : text;
        return shown.replaceAll("[^\\x20-\\x7e]", "?");
    }
}
