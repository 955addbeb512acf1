package net.geneticreanimation.render;

import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The {@link WormIcon} as the files installers take: one PNG per size (Linux desktops), an
 * {@code .ico} (Windows) and an {@code .icns} (macOS), both of which hold PNGs, so no other
 * encoder is needed. {@code main} writes them into {@code packaging/icons}.
 *
 * <p>Thread-safe: it holds no state.
 */
public final class IconFiles {
    public static final String NAME = "genetic-reanimation";
    /** The macOS icon's sizes, each with the type its PNG is stored under; macOS has no PNG type for 48 px. */
    private static final Map<Integer, String> ICNS_TYPES = icnsTypes();

    private IconFiles() {
    }

    private static Map<Integer, String> icnsTypes() {
        Map<Integer, String> types = new LinkedHashMap<>();
        types.put(16, "icp4");
        types.put(32, "icp5");
        types.put(64, "icp6");
        types.put(128, "ic07");
        types.put(256, "ic08");
        types.put(512, "ic09");
        return types;
    }

    /** The name of the PNG at {@code size}: {@code genetic-reanimation-<size>.png}. */
    public static String pngName(int size) {
        return NAME + "-" + size + ".png";
    }

    /** Every icon file, by file name, in a fixed order. */
    public static Map<String, byte[]> all() {
        Map<String, byte[]> files = new LinkedHashMap<>();
        for (int size : WormIcon.SIZES) {
            files.put(pngName(size), WormIcon.png(size));
        }
        files.put(NAME + ".ico", ico(WormIcon.SIZES));
        files.put(NAME + ".icns", icns());
        return files;
    }

    /** A Windows icon holding a PNG per size (Windows Vista and later read PNG entries). */
    static byte[] ico(List<Integer> sizes) {
        List<byte[]> images = sizes.stream().map(WormIcon::png).toList();
        int headerBytes = 6 + 16 * images.size();
        int total = headerBytes + images.stream().mapToInt(image -> image.length).sum();
        ByteBuffer out = ByteBuffer.allocate(total).order(ByteOrder.LITTLE_ENDIAN);
        out.putShort((short) 0).putShort((short) 1).putShort((short) images.size());
        int offset = headerBytes;
        for (int i = 0; i < images.size(); i++) {
            int size = sizes.get(i);
            // A width or height of 0 means 256: the field is one byte.
            out.put((byte) (size >= 256 ? 0 : size)).put((byte) (size >= 256 ? 0 : size));
            out.put((byte) 0).put((byte) 0).putShort((short) 1).putShort((short) 32);
            out.putInt(images.get(i).length).putInt(offset);
            offset += images.get(i).length;
        }
        images.forEach(out::put);
        return out.array();
    }

    /** A macOS icon: the {@code icns} header, then one PNG chunk per size, lengths big-endian. */
    static byte[] icns() {
        ByteArrayOutputStream chunks = new ByteArrayOutputStream();
        try (DataOutputStream out = new DataOutputStream(chunks)) {
            for (Map.Entry<Integer, String> type : ICNS_TYPES.entrySet()) {
                byte[] png = WormIcon.png(type.getKey());
                out.write(type.getValue().getBytes(StandardCharsets.US_ASCII));
                out.writeInt(8 + png.length);
                out.write(png);
            }
            ByteArrayOutputStream file = new ByteArrayOutputStream();
            try (DataOutputStream header = new DataOutputStream(file)) {
                header.write("icns".getBytes(StandardCharsets.US_ASCII));
                header.writeInt(8 + chunks.size());
                header.write(chunks.toByteArray());
            }
            return file.toByteArray();
        } catch (IOException e) {
            throw new UncheckedIOException("writing into memory failed", e);
        }
    }

    /** Writes every icon file into the folder {@code args[0]} (default {@code packaging/icons}). */
    public static void main(String[] args) throws IOException {
        Path folder = Path.of(args.length > 0 ? args[0] : "packaging/icons");
        Files.createDirectories(folder);
        for (Map.Entry<String, byte[]> file : all().entrySet()) {
            Files.write(folder.resolve(file.getKey()), file.getValue());
            System.out.println(folder.resolve(file.getKey()));
        }
    }
}
