package net.geneticreanimation.gui.editor;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.AtomicFiles;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InputFiles;

/**
 * The body editor's files: a {@code .body} file opened as a {@link BodyDraft} and a valid draft
 * written as one. What is written is the file's canonical form: the comment (and blank) lines
 * that head the file as they were, then {@link BodyFile#format}'s lines (parts, joints, the
 * track line; every number the shortest text that reads back to it; one line feed after each).
 * Comments further down are not kept. A shipped body opened and saved unchanged is the same
 * file, byte for byte. Thread-safe.
 */
public final class BodyText {
    private BodyText() {
    }

    /** The body in {@code file}, as a draft headed by the file's leading comments. */
    public static BodyDraft open(Path file) throws InputFileException {
        BodyDefinition body = BodyFile.read(file);
        String text = new String(InputFiles.read(file, BodyFile.MAX_BYTES, "body file"), StandardCharsets.ISO_8859_1);
        return BodyDraft.of(body, header(text));
    }

    /** The name of the body in {@code file}, as the reader names it: the file's name without {@code .body}, or "body". */
    public static String nameOf(Path file) {
        String name = file.getFileName() == null ? "body" : file.getFileName().toString();
        name = name.endsWith(".body") ? name.substring(0, name.length() - ".body".length()) : name;
        return name.matches("[A-Za-z][A-Za-z0-9_-]{0,39}") ? name : "body";
    }

    /** The comment and blank lines before the first line that is neither (a file read as a body has one). */
    static List<String> header(String text) {
        List<String> header = new ArrayList<>();
        for (String line : withoutByteOrderMark(text).split("\r?\n", -1)) {
            String trimmed = line.strip();
            if (!trimmed.isEmpty() && !trimmed.startsWith("#")) {
                break;
            }
            header.add(line);
        }
        return header;
    }

    /** The text without the UTF-8 byte order mark (read as ISO-8859-1) that the reader skips too. */
    private static String withoutByteOrderMark(String text) {
        return text.startsWith("\u00EF\u00BB\u00BF") ? text.substring(3) : text;
    }

    /** The file's text for {@code body} headed by {@code header}: the canonical form. */
    public static String format(BodyDefinition body, List<String> header) {
        StringBuilder text = new StringBuilder();
        for (String line : header) {
            text.append(line).append('\n');
        }
        return text.append(BodyFile.format(body)).toString();
    }

    /**
     * Writes {@code draft}, which must be a body, to {@code target} atomically and reads it back:
     * the draft as the file now is, named after it.
     *
     * @throws IllegalArgumentException if the draft has a problem (the editor saves no such draft)
     */
    public static BodyDraft save(BodyDraft draft, Path target) throws IOException, InputFileException {
        BodyDefinition body = draft.body().orElseThrow(() -> new IllegalArgumentException(
                "a body with a problem cannot be saved: " + draft.problem().orElseThrow().message()));
        AtomicFiles.write(target, format(body, draft.header()).getBytes(StandardCharsets.ISO_8859_1));
        return open(target);
    }
}
