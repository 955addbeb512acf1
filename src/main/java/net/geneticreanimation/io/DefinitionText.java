package net.geneticreanimation.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Pattern;

/**
 * What the body file and the terrain file share: a named definition as lines of text, read from
 * a file (named after it), from the program's own resources, or from the one line a run's
 * {@code run.properties} keeps it on ("name: line; line; ..."). Each file parses the lines itself.
 */
final class DefinitionText {
    /** A definition's name: its file's without the extension, or the part of an inline one before the colon. */
    static final Pattern NAME = Pattern.compile("[A-Za-z][A-Za-z0-9_-]{0,39}");
    /** A definition written inline: a name, a colon and a space, then its lines. */
    static final Pattern INLINE = Pattern.compile("[A-Za-z][A-Za-z0-9_-]{0,39}: .*", Pattern.DOTALL);

    private DefinitionText() {
    }

    /** {@code file}'s name without {@code extension}, or {@code fallback} if that is no name. */
    static String nameOf(Path file, String extension, String fallback) {
        String name = file.getFileName() == null ? fallback : file.getFileName().toString();
        name = name.endsWith(extension) ? name.substring(0, name.length() - extension.length()) : name;
        return NAME.matcher(name).matches() ? name : fallback;
    }

    /** The lines of {@code file}, at most {@code maxBytes} long ({@code what} names it in a refusal). */
    static List<String> readLines(Path file, long maxBytes, String what) throws InputFileException {
        return lines(new String(InputFiles.read(file, maxBytes, what), StandardCharsets.ISO_8859_1));
    }

    /** The lines of the shipped {@code kind} {@code name} at {@code resource}; its absence is the program's fault. */
    static List<String> shippedLines(String resource, String kind, String name) {
        try (InputStream in = DefinitionText.class.getResourceAsStream(resource)) {
            if (in == null) {
                throw new IllegalStateException("the shipped " + kind + " " + name + " is missing from the program");
            }
            return lines(new String(in.readAllBytes(), StandardCharsets.ISO_8859_1));
        } catch (IOException e) {
            throw new IllegalStateException("cannot read the shipped " + kind + " " + name, e);
        }
    }

    /** The name of a definition written inline (text matching {@link #INLINE}). */
    static String inlineName(String text) {
        return text.substring(0, text.indexOf(':'));
    }

    /** The lines of a definition written inline (text matching {@link #INLINE}). */
    static List<String> inlineLines(String text) {
        return List.of(text.substring(text.indexOf(':') + 1).split(";", -1));
    }

    /** {@code lines} as a file's text, each ending in a line break. */
    static String format(List<String> lines) {
        StringBuilder text = new StringBuilder();
        for (String line : lines) {
            text.append(line).append('\n');
        }
        return text.toString();
    }

    /** {@code name} and {@code lines} on one line, as {@code run.properties} keeps them. */
    static String inline(String name, List<String> lines) {
        return name + ": " + String.join("; ", lines);
    }

    private static List<String> lines(String text) {
        return List.of(text.split("\r?\n", -1));
    }
}
