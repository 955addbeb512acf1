package net.geneticreanimation.render;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.Iterator;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageOutputStream;
import javax.imageio.stream.MemoryCacheImageOutputStream;

/**
 * Writes an animated GIF with the JDK's own GIF encoder: every frame shown for the same delay,
 * looping forever. The delay and the loop live in the per-frame metadata tree (the Graphic
 * Control Extension and the NETSCAPE2.0 application extension), which is the only way
 * ImageIO offers to set them. An indexed frame keeps its own palette, and frames that share
 * the first one's palette are written without a colour table of their own; an RGB frame is
 * given a palette by the encoder, which is slow. The GIF is built in memory; {@link #toBytes()}
 * gives the file.
 *
 * <p>Not thread-safe.
 */
public final class GifWriter implements AutoCloseable {
    private static final String FORMAT = "javax_imageio_gif_image_1.0";

    private final int delayCentiseconds;
    private final ByteArrayOutputStream bytes = new ByteArrayOutputStream();
    private final ImageOutputStream output;
    private final ImageWriter writer;
    private int frames;
    private boolean finished;

    /** @param delayCentiseconds how long each frame shows, in hundredths of a second, 1..65535 */
    public GifWriter(int delayCentiseconds) throws IOException {
        if (delayCentiseconds < 1 || delayCentiseconds > 0xFFFF) {
            throw new IllegalArgumentException("GIF frame delay must be 1..65535 cs, was " + delayCentiseconds);
        }
        this.delayCentiseconds = delayCentiseconds;
        Iterator<ImageWriter> writers = ImageIO.getImageWritersByFormatName("gif");
        if (!writers.hasNext()) {
            throw new IllegalStateException("this Java runtime has no GIF encoder");
        }
        this.writer = writers.next();
        this.output = new MemoryCacheImageOutputStream(bytes);
        writer.setOutput(output);
        writer.prepareWriteSequence(null);
    }

    /** Appends a frame. */
    public void add(BufferedImage image) throws IOException {
        add(image, -1);
    }

    /**
     * Appends a frame drawn over the one before, its pixels of index {@code transparentIndex}
     * (-1: none) leaving that one's showing.
     */
    public void add(BufferedImage image, int transparentIndex) throws IOException {
        if (finished) {
            throw new IllegalStateException("the GIF is finished");
        }
        ImageWriteParam param = writer.getDefaultWriteParam();
        // The constructor, not createFromRenderedImage: that one gives an indexed image of a
        // standard type the standard palette instead of the image's own.
        IIOMetadata metadata = writer.getDefaultImageMetadata(new ImageTypeSpecifier(image), param);
        IIOMetadataNode root = (IIOMetadataNode) metadata.getAsTree(FORMAT);
        IIOMetadataNode control = child(root, "GraphicControlExtension");
        control.setAttribute("disposalMethod", "none");
        control.setAttribute("userInputFlag", "FALSE");
        control.setAttribute("transparentColorFlag", transparentIndex >= 0 ? "TRUE" : "FALSE");
        control.setAttribute("delayTime", Integer.toString(delayCentiseconds));
        control.setAttribute("transparentColorIndex", Integer.toString(Math.max(0, transparentIndex)));
        if (frames == 0) {
            IIOMetadataNode application = new IIOMetadataNode("ApplicationExtension");
            application.setAttribute("applicationID", "NETSCAPE");
            application.setAttribute("authenticationCode", "2.0");
            // Sub-block 1, then the loop count as a little-endian 16-bit number: 0 loops forever.
            application.setUserObject(new byte[] {1, 0, 0});
            child(root, "ApplicationExtensions").appendChild(application);
        }
        metadata.setFromTree(FORMAT, root);
        writer.writeToSequence(new IIOImage(image, null, metadata), param);
        frames++;
    }

    private static IIOMetadataNode child(IIOMetadataNode parent, String name) {
        for (int i = 0; i < parent.getLength(); i++) {
            if (parent.item(i).getNodeName().equals(name)) {
                return (IIOMetadataNode) parent.item(i);
            }
        }
        IIOMetadataNode node = new IIOMetadataNode(name);
        parent.appendChild(node);
        return node;
    }

    public int frames() {
        return frames;
    }

    /** Ends the GIF and returns the whole file. */
    public byte[] toBytes() throws IOException {
        if (frames == 0) {
            throw new IllegalStateException("a GIF needs at least one frame");
        }
        if (!finished) {
            writer.endWriteSequence();
            output.flush();
            finished = true;
        }
        return bytes.toByteArray();
    }

    @Override
    public void close() throws IOException {
        writer.dispose();
        output.close();
    }
}
