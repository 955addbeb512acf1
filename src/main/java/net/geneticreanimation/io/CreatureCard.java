package net.geneticreanimation.io;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.function.UnaryOperator;
import java.util.regex.Pattern;
import net.geneticreanimation.evolution.Genome;

/**
 * One individual in one small text file that replays it exactly anywhere (docs/cards.md): its
 * name and note, its recorded fitness, its genome, and every setting that affects its life as a
 * run's {@code run.properties} holds them (the body inline), closed by a SHA-256 checksum of
 * every byte before it. A card of a newer format or model, a changed byte, a missing line, a
 * genome that does not fit its body and everything a population file refuses in a genome are
 * refused as {@code file:line: problem}. Immutable, validated; reading and writing are
 * stateless and thread-safe.
 *
 * @param name            what the creature is called: 1 to {@link #MAX_NAME} characters, no control characters
 * @param note            anything worth knowing about it (may be empty): up to {@link #MAX_NOTE} characters, one line
 * @param config          every setting of its life
 * @param genome          its genome, as long as {@code config}'s body and brain need
 * @param recordedFitness the fitness it was recorded with (NaN if none was)
 */
public record CreatureCard(String name, String note, RunConfig config, Genome genome, double recordedFitness) {
    /** How a card's file name ends. */
    public static final String EXTENSION = ".creature";
    /** The card format this program reads and writes; a card of a later one is refused. */
    public static final int FORMAT = 1;
    public static final int MAX_NAME = 80;
    public static final int MAX_NOTE = 2000;
    /** Room for the longest genome a population file allows, each gene printed in full, and every setting. */
    static final long MAX_BYTES = 1024 * 1024;
    static final String FORMAT_KEY = "card";
    static final String NAME_KEY = "name";
    static final String NOTE_KEY = "note";
    static final String FITNESS_KEY = "fitness";
    static final String GENOME_KEY = "genome";
    static final String CHECKSUM_KEY = "checksum";
    static final String CHECKSUM_PREFIX = CHECKSUM_KEY + "=sha256:";
    private static final List<String> CARD_KEYS = List.of(FORMAT_KEY, NAME_KEY, NOTE_KEY, FITNESS_KEY, GENOME_KEY);
    private static final Pattern HEX = Pattern.compile("[0-9a-f]{64}");
    private static final Pattern WHITE_SPACE = Pattern.compile("\\s+");
    private static final String HEADER = "# A Genetic Reanimation creature card (docs/cards.md): one individual that replays"
            + " exactly.\n# Replay it with: genetic-reanimation replay THIS.creature --headless --check\n";
    private static final String SETTINGS_HEADER = "# Every setting that affects its life, as a run's run.properties"
            + " holds them (the body inline).\n";

    public CreatureCard {
        name = name == null ? null : name.strip();
        note = note == null ? null : note.strip();
        Objects.requireNonNull(config, "config");
        Objects.requireNonNull(genome, "genome");
        String why = whyNotName(name);
        if (why == null) {
            why = whyNotNote(note);
        }
        if (why == null && genome.length() != config.genomeLength()) {
            why = "its genome has " + genome.length() + " genes, its body and brain need " + config.genomeLength();
        }
        if (why == null && !Double.isNaN(recordedFitness) && !Double.isFinite(recordedFitness)) {
            why = "its recorded fitness must be finite or NaN, was " + recordedFitness;
        }
        if (why != null) {
            throw new IllegalArgumentException(why);
        }
    }

    /** Why {@code name} cannot name a card, or null if it can: the one place that rule lives. */
    public static String whyNotName(String name) {
        if (name == null || name.isBlank()) {
            return "a card's name must not be empty";
        }
        if (name.length() > MAX_NAME) {
            return "a card's name must be at most " + MAX_NAME + " characters, was " + name.length();
        }
        return controlCharacter(name) ? "a card's name must be one line, without control characters" : null;
    }

    /** Why {@code note} cannot be a card's note, or null if it can. */
    public static String whyNotNote(String note) {
        if (note == null) {
            return "a card's note must not be missing";
        }
        if (note.length() > MAX_NOTE) {
            return "a card's note must be at most " + MAX_NOTE + " characters, was " + note.length();
        }
        return controlCharacter(note) ? "a card's note must be one line, without control characters" : null;
    }

    private static boolean controlCharacter(String text) {
        return text.codePoints().anyMatch(Character::isISOControl);
    }

    /** Whether {@code file} is named as a card is, {@code *.creature} (any case). */
    public static boolean isCard(Path file) {
        Path name = file.getFileName();
        return name != null && name.toString().toLowerCase(Locale.ROOT).endsWith(EXTENSION);
    }

    /**
     * The name a card of {@code saved} is given unless one is chosen: its folder, then its file's
     * name unless it is a run's {@code best.txt}, then its index unless it is the first, e.g.
     * "roller", "seed4 best-12", "seed4 generation-3 #7".
     */
    public static String suggestedName(SavedGenome saved) {
        Path absolute = saved.file().toAbsolutePath().normalize();
        String file = absolute.getFileName().toString().replaceFirst("\\.[^.]*$", "");
        Path parent = absolute.getParent() == null ? null : absolute.getParent().getFileName();
        String name = parent == null ? file : file.equals("best") ? parent.toString() : parent + " " + file;
        name = (saved.index() > 0 ? name + " #" + saved.index() : name).replaceAll("\\p{Cntrl}", "?");
        return name.length() > MAX_NAME ? name.substring(0, MAX_NAME) : name;
    }

    /** The card as {@code file} holds it, written by program version {@code version}: UTF-8, lines ended by \n. */
    public String format(String version) {
        StringBuilder text = new StringBuilder(HEADER);
        line(text, FORMAT_KEY, Integer.toString(FORMAT));
        line(text, NAME_KEY, name);
        line(text, NOTE_KEY, note);
        line(text, FITNESS_KEY, Double.toString(recordedFitness));
        text.append(GENOME_KEY).append('=');
        for (int i = 0; i < genome.length(); i++) {
            text.append(i == 0 ? "" : " ").append(genome.gene(i));
        }
        text.append('\n').append(SETTINGS_HEADER);
        line(text, SettingsFile.VERSION_KEY, version);
        for (Map.Entry<Setting<?>, String> setting : config.toValues().entrySet()) {
            line(text, setting.getKey().key(), setting.getValue());
        }
        byte[] body = text.toString().getBytes(StandardCharsets.UTF_8);
        return text.append(CHECKSUM_PREFIX).append(sha256(body)).append('\n').toString();
    }

    private static void line(StringBuilder text, String key, String value) {
        text.append(key).append('=').append(value).append('\n');
    }

    /** Writes the card atomically to {@code file}. */
    public void write(Path file, String version) throws IOException {
        AtomicFiles.write(file, format(version).getBytes(StandardCharsets.UTF_8));
    }

    /** Its replay as a saved genome read from {@code file}, with the card's own settings. */
    public SavedGenome saved(Path file) {
        return new SavedGenome(file, 0, genome, recordedFitness, config, "the card's own");
    }

    /**
     * Reads a card.
     *
     * @throws InputFileException     naming the file and line of the first problem
     * @throws InvalidSettingException naming the file and line of a setting out of range, or of another model
     */
    public static CreatureCard read(Path file) throws InputFileException, InvalidSettingException {
        byte[] bytes = InputFiles.read(file, MAX_BYTES, "creature card");
        // ISO-8859-1 maps every byte to one character, so lines and their numbers are the bytes'.
        String text = new String(bytes, StandardCharsets.ISO_8859_1);
        List<String> lines = text.lines().toList();
        if (lines.isEmpty()) {
            throw new InputFileException(file, 1, "file is empty");
        }
        checkSum(file, bytes, lines);
        Map<String, Integer> at = new LinkedHashMap<>();
        List<String> settingsLines = new ArrayList<>(lines.size());
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i).strip();
            int equals = line.indexOf('=');
            String key = equals < 0 ? "" : line.substring(0, equals).strip();
            boolean cardLine = CARD_KEYS.contains(key) || i == lines.size() - 1;
            if (CARD_KEYS.contains(key) && at.putIfAbsent(key, i + 1) != null) {
                throw new InputFileException(file, i + 1, "'" + key + "' is set twice");
            }
            // The card's own lines read as comments to the settings, which keeps their line numbers.
            settingsLines.add(cardLine ? "#" : lines.get(i));
        }
        int last = lines.size();
        for (String key : CARD_KEYS) {
            if (!at.containsKey(key)) {
                throw new InputFileException(file, last, "no '" + key + "=' line; a card holds the lines "
                        + String.join(", ", CARD_KEYS) + ", every setting and a checksum (docs/cards.md)");
            }
        }
        int format = format(file, at.get(FORMAT_KEY), value(lines, at.get(FORMAT_KEY)));
        checkModelFirst(file, lines);
        SettingValues values = SettingsFile.parse(file, String.join("\n", settingsLines));
        for (Setting<?> setting : Setting.values()) {
            if (!values.has(setting) && setting.valueBeforeItExisted() != null) {
                // A setting added after the card was written: the value that means its behaviour from before.
                values = values.with(setting, setting.valueBeforeItExisted(), file + " (no " + setting.key() + ")");
            }
            if (!values.has(setting)) {
                throw new InputFileException(file, last, "no '" + setting.key() + "=' line; a card holds every "
                        + "setting that affects its life (card format " + format + ")");
            }
        }
        RunConfig config = RunConfig.from(values);
        String name = text(file, at.get(NAME_KEY), value(lines, at.get(NAME_KEY)), CreatureCard::whyNotName);
        String note = text(file, at.get(NOTE_KEY), value(lines, at.get(NOTE_KEY)), CreatureCard::whyNotNote);
        int fitnessLine = at.get(FITNESS_KEY);
        double fitness = PopulationFile.recordedFitness(file, fitnessLine, value(lines, fitnessLine));
        Genome genome = genome(file, at.get(GENOME_KEY), value(lines, at.get(GENOME_KEY)), config);
        return new CreatureCard(name, note, config, genome, fitness);
    }

    /** Refuses a card whose last line is not a checksum of every byte before it. */
    private static void checkSum(Path file, byte[] bytes, List<String> lines) throws InputFileException {
        int last = lines.size();
        String line = lines.get(last - 1);
        if (!line.startsWith(CHECKSUM_PREFIX)) {
            throw new InputFileException(file, last, "the last line must be the checksum, '" + CHECKSUM_PREFIX
                    + "' and 64 hex digits, found '" + Numbers.excerpt(line) + "'");
        }
        String sum = line.substring(CHECKSUM_PREFIX.length());
        if (!HEX.matcher(sum).matches() || bytes[bytes.length - 1] != '\n') {
            throw new InputFileException(file, last, "the checksum must be 64 lower-case hex digits and the line's"
                    + " end, found '" + Numbers.excerpt(sum) + "'");
        }
        int start = bytes.length - line.length() - 1;
        byte[] rest = Arrays.copyOf(bytes, start);
        if (start < 1 || rest[start - 1] != '\n' || !sha256(rest).equals(sum)) {
            throw new InputFileException(file, last, "the checksum does not match the card: it was changed or damaged"
                    + " after it was written (a card is checked byte for byte; carry it as a binary file)");
        }
    }

    /**
     * Refuses a card of a model this program does not simulate before its settings are read:
     * a newer model's card may hold settings this program does not know, and the model is the reason.
     */
    private static void checkModelFirst(Path file, List<String> lines) throws InvalidSettingException {
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i).strip();
            if (line.startsWith(Setting.MODEL.key() + "=")) {
                RunConfig.checkModel(new SettingValues.Value(value(lines, i + 1), file + ":" + (i + 1)));
                return;
            }
        }
    }

    private static int format(Path file, int line, String value) throws InputFileException {
        Long format = Numbers.integer(value);
        if (format == null || format < 1) {
            throw new InputFileException(file, line, "the card format must be a whole number from 1, was '"
                    + Numbers.excerpt(value) + "'");
        }
        if (format > FORMAT) {
            throw new InputFileException(file, line, "card format " + format + " is newer than this program reads ("
                    + FORMAT + "); replay it with the program version that wrote it");
        }
        return (int) (long) format;
    }

    /** A line's text as UTF-8, checked by {@code why} (which says why not, or null). */
    private static String text(Path file, int line, String value, UnaryOperator<String> why)
            throws InputFileException {
        String decoded;
        try {
            decoded = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT)
                    .decode(ByteBuffer.wrap(value.getBytes(StandardCharsets.ISO_8859_1))).toString();
        } catch (CharacterCodingException e) {
            throw new InputFileException(file, line, "is not UTF-8 text");
        }
        String problem = why.apply(decoded);
        if (problem != null) {
            throw new InputFileException(file, line, problem);
        }
        return decoded;
    }

    private static Genome genome(Path file, int line, String value, RunConfig config) throws InputFileException {
        String[] tokens = value.isEmpty() ? new String[0] : WHITE_SPACE.split(value);
        if (tokens.length != config.genomeLength()) {
            throw new InputFileException(file, line, "the genome has " + tokens.length + " genes, but its body and"
                    + " brain need " + config.genomeLength() + " (" + config.brainSettings() + ")");
        }
        double[] genes = new double[tokens.length];
        for (int i = 0; i < genes.length; i++) {
            genes[i] = PopulationFile.gene(file, line, tokens[i], i + 1);
        }
        return new Genome(genes);
    }

    /** The value of line {@code line} (1-based), a {@code key=value} line. */
    private static String value(List<String> lines, int line) {
        String text = lines.get(line - 1).strip();
        return text.substring(text.indexOf('=') + 1).strip();
    }

    /** The SHA-256 of {@code bytes} as 64 lower-case hex digits. */
    static String sha256(byte[] bytes) {
        try {
            return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(bytes));
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java runtime has SHA-256", e);
        }
    }
}
