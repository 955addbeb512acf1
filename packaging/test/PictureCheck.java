import java.awt.image.BufferedImage;
import java.io.File;
import java.util.HashSet;
import java.util.Set;
import javax.imageio.ImageIO;

/**
 * Checks a picture for scripts/package-test.sh: java packaging/test/PictureCheck.java FILE W H COLOURS
 * passes (exit 0) if FILE is a picture at least W x H pixels (exactly, when W and H are prefixed
 * with '='), holding at least COLOURS distinct colours: a window really drawn, not a blank one.
 */
public final class PictureCheck {
    public static void main(String[] args) throws Exception {
        BufferedImage image = ImageIO.read(new File(args[0]));
        if (image == null) {
            fail(args[0] + ": not a picture");
        }
        boolean exact = args[1].startsWith("=");
        int width = Integer.parseInt(args[1].replace("=", ""));
        int height = Integer.parseInt(args[2].replace("=", ""));
        int colours = Integer.parseInt(args[3]);
        if (exact ? image.getWidth() != width || image.getHeight() != height
                : image.getWidth() < width || image.getHeight() < height) {
            fail(args[0] + ": " + image.getWidth() + " x " + image.getHeight() + " px; expected "
                    + (exact ? "" : "at least ") + width + " x " + height);
        }
        Set<Integer> seen = new HashSet<>();
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                seen.add(image.getRGB(x, y));
            }
        }
        if (seen.size() < colours) {
            fail(args[0] + ": only " + seen.size() + " colours; expected at least " + colours);
        }
        System.out.println(args[0] + ": " + image.getWidth() + " x " + image.getHeight() + " px, " + seen.size()
                + " colours");
    }

    private static void fail(String message) {
        System.err.println("picture check failed: " + message);
        System.exit(1);
    }
}
