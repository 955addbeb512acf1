package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.Window;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ExecutorService;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.DefaultListCellRenderer;
import javax.swing.DefaultListModel;
import javax.swing.ImageIcon;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JScrollPane;
import javax.swing.KeyStroke;
import javax.swing.ListSelectionModel;
import javax.swing.SwingUtilities;

/**
 * File &gt; Gallery: the shipped recordings and the user's cards, each a tile with its
 * thumbnail, name, body, task and fitness; a click (or Enter) replays it in the window. The
 * shelves are read and the thumbnails drawn on a background thread, each shown as it is ready.
 *
 * <p>Confined to the Event Dispatch Thread, apart from that thread.
 */
final class Gallery extends JDialog {
    private final DefaultListModel<GalleryEntry> entries = new DefaultListModel<>();
    private final JList<GalleryEntry> tiles = new JList<>(entries);
    private final Map<GalleryEntry, ImageIcon> thumbnails = new HashMap<>();
    private final JLabel status = new JLabel("Reading the gallery ...");

    /**
     * Opens the gallery of {@code recordings} and {@code cards} over {@code owner}, reading them
     * on {@code background}; {@code replay} is told the entry chosen.
     */
    Gallery(Window owner, Optional<Path> recordings, Path cards, ExecutorService background,
            Consumer<GalleryEntry> replay) {
        super(owner, "Gallery", ModalityType.MODELESS);
        tiles.setName("gallery");
        tiles.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        tiles.setLayoutOrientation(JList.HORIZONTAL_WRAP);
        tiles.setVisibleRowCount(-1);
        tiles.setCellRenderer(new Tile());
        tiles.addMouseListener(new MouseAdapter() {
            @Override
            public void mouseClicked(MouseEvent e) {
                int index = tiles.locationToIndex(e.getPoint());
                if (index >= 0 && tiles.getCellBounds(index, index).contains(e.getPoint())) {
                    replay.accept(entries.get(index));
                }
            }
        });
        tiles.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_ENTER, 0), "replay");
        tiles.getActionMap().put("replay", Shortcuts.action("Replay", null, e -> {
            GalleryEntry chosen = tiles.getSelectedValue();
            if (chosen != null) {
                replay.accept(chosen);
            }
        }));
        getRootPane().registerKeyboardAction(e -> dispose(), KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0),
                JComponent.WHEN_IN_FOCUSED_WINDOW);
        status.setName("gallery status");
        status.setBorder(BorderFactory.createEmptyBorder(4, 8, 4, 8));
        add(new JScrollPane(tiles), BorderLayout.CENTER);
        add(status, BorderLayout.SOUTH);
        setSize(new Dimension(760, 560));
        setLocationRelativeTo(owner);
        background.submit(() -> {
            GalleryEntry.Shelves shelves = GalleryEntry.read(recordings, cards);
            SwingUtilities.invokeLater(() -> show(shelves, cards));
            for (GalleryEntry entry : shelves.entries()) {
                BufferedImage thumbnail = entry.thumbnail();
                SwingUtilities.invokeLater(() -> {
                    thumbnails.put(entry, new ImageIcon(thumbnail));
                    tiles.repaint();
                });
            }
        });
    }

    private void show(GalleryEntry.Shelves shelves, Path cards) {
        shelves.entries().forEach(entries::addElement);
        long shipped = shelves.entries().stream().filter(GalleryEntry::shipped).count();
        String text = shipped + " shipped, " + (shelves.entries().size() - shipped) + " of yours in " + cards
                + ". Click one to replay it.";
        if (!shelves.problems().isEmpty()) {
            text += " Not shown: " + String.join("; ", shelves.problems());
        }
        status.setText(text);
        status.setToolTipText(text);
    }

    /** The tiles shown, in order. */
    JList<GalleryEntry> tiles() {
        return tiles;
    }

    /** Whether {@code entry}'s thumbnail is drawn. */
    boolean hasThumbnail(GalleryEntry entry) {
        return thumbnails.containsKey(entry);
    }

    /** The status line: how many of each, and what could not be read. */
    String status() {
        return status.getText();
    }

    /** A tile: the thumbnail above its words. */
    private final class Tile extends DefaultListCellRenderer {
        @Override
        public Component getListCellRendererComponent(JList<?> list, Object value, int index, boolean selected,
                                                      boolean focused) {
            super.getListCellRendererComponent(list, value, index, selected, focused);
            GalleryEntry entry = (GalleryEntry) value;
            setIcon(thumbnails.get(entry));
            setText("<html><b>" + escape(entry.name()) + "</b>" + (entry.shipped() ? " (shipped)" : "")
                    + "<br>body " + escape(entry.body().name()) + ", task " + entry.task() + "<br>fitness "
                    + entry.fitness() + "</html>");
            setVerticalTextPosition(BOTTOM);
            setHorizontalTextPosition(CENTER);
            setHorizontalAlignment(CENTER);
            setPreferredSize(new Dimension(236, 226));
            setBorder(BorderFactory.createEmptyBorder(6, 6, 6, 6));
            return this;
        }
    }

    private static String escape(String text) {
        return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }
}
