package net.geneticreanimation.cli;

import net.geneticreanimation.io.Numbers;
import picocli.CommandLine;

/**
 * Numeric options read as the files read numbers ({@link Numbers}): picocli's own converters
 * also take {@code 0x10}, {@code 0x1p-1} and {@code 0.5f}, which a settings file refuses, so
 * that one value would be accepted in one place and not in the other. Stateless.
 */
final class StrictNumbers {
    private StrictNumbers() {
    }

    /** Registers the strict converters on {@code commandLine} and every subcommand it has. */
    static void install(CommandLine commandLine) {
        CommandLine.ITypeConverter<Integer> ints = text -> (int) whole(text, Integer.MIN_VALUE, Integer.MAX_VALUE);
        CommandLine.ITypeConverter<Long> longs = text -> whole(text, Long.MIN_VALUE, Long.MAX_VALUE);
        CommandLine.ITypeConverter<Double> doubles = text -> {
            Double value = Numbers.decimal(text);
            if (value == null) {
                throw new CommandLine.TypeConversionException("'" + text + "' is not a finite decimal number");
            }
            return value;
        };
        commandLine.registerConverter(Integer.class, ints);
        commandLine.registerConverter(Integer.TYPE, ints);
        commandLine.registerConverter(Long.class, longs);
        commandLine.registerConverter(Long.TYPE, longs);
        commandLine.registerConverter(Double.class, doubles);
        commandLine.registerConverter(Double.TYPE, doubles);
    }

    private static long whole(String text, long min, long max) {
        Long value = Numbers.integer(text);
        if (value == null || value < min || value > max) {
            throw new CommandLine.TypeConversionException("'" + text + "' is not a whole number"
                    + (value == null ? "" : " in " + min + ".." + max));
        }
        return value;
    }
}
