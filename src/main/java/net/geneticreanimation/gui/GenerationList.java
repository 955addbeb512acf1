package net.geneticreanimation.gui;

import java.awt.Component;
import java.awt.Dimension;
import java.awt.Font;
import java.util.Locale;
import javax.swing.AbstractListModel;
import javax.swing.BorderFactory;
import javax.swing.DefaultListCellRenderer;
import javax.swing.JList;
import javax.swing.JScrollPane;
import javax.swing.ListSelectionModel;
import javax.swing.border.TitledBorder;
import net.geneticreanimation.evolution.FitnessStats;
import net.geneticreanimation.evolution.Generation;

/**
 * The finished generations of the run shown, newest last, read from the {@link ViewerModel}
 * (which stores them; this list keeps none of its own). Choosing one asks the model to replay
 * its best; the one replayed is highlighted. While the pointer moves over the list the model
 * holds still ({@link PointerHold}), so a running evolution never scrolls or changes what is under the pointer.
 * Confined to the Event Dispatch Thread.
 */
final class GenerationList extends JScrollPane {
    private static final String SAMPLE_ROW = "9999  max 99999.99  mean 99999.99  (99 failed)";
    private final ViewerModel model;
    private final Rows rows = new Rows();
    private final JList<Generation> list = new JList<>(rows);
    /** Shows a generation as {@link #describe} does; any other value as its text. */
    private final DefaultListCellRenderer renderer = new DefaultListCellRenderer() {
        @Override
        public Component getListCellRendererComponent(JList<?> l, Object value, int index, boolean selected,
                                                      boolean focus) {
            Object text = value instanceof Generation generation ? describe(generation) : value;
            return super.getListCellRendererComponent(l, text, index, selected, focus);
        }
    };
    private static final String TITLE = "Generations";
    /** The fewest rows the list shows, at the window's minimum size too. */
    static final int MIN_ROWS = 6;
    private final TitledBorder title = BorderFactory.createTitledBorder(TITLE);
    private final PointerHold hold;
    private boolean quiet;

    /** The model's generations as list rows. */
    private final class Rows extends AbstractListModel<Generation> {
        @Override
        public int getSize() {
            return model.generations().size();
        }

        @Override
        public Generation getElementAt(int index) {
            return model.generations().get(index);
        }

        void added() {
            int last = getSize() - 1;
            fireIntervalAdded(this, last, last);
        }

        void replaced() {
            fireContentsChanged(this, 0, Integer.MAX_VALUE);
        }
    }

    GenerationList(ViewerModel model) {
        this.model = model;
        list.setName("generations");
        list.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        // Fixed-width digits, so the columns line up whatever the number of digits.
        list.setFont(new Font(Font.MONOSPACED, Font.PLAIN, list.getFont().getSize()));
        list.setCellRenderer(renderer);
        // Fixed row sizes spare the list from measuring every row again each time a generation is
        // added, which grew with the run (hundreds of rows, several times a second, on the Swing
        // thread): every row is as high as a sample, and as wide as the widest so far, measured
        // once per row as it arrives.
        list.setFixedCellHeight(rowSize(SAMPLE_ROW).height);
        // Room for a few rows whatever the window's height: the settings above scroll instead.
        setMinimumSize(new Dimension(0, MIN_ROWS * list.getFixedCellHeight() + 40));
        list.addListSelectionListener(e -> {
            if (!quiet && !e.getValueIsAdjusting() && list.getSelectedValue() != null) {
                model.chooseGeneration(list.getSelectedValue().number());
            }
        });
        hold = PointerHold.on(list, held -> {
            model.setHeld(held);
            // Say so on screen: while the pointer moves here, following waits.
            title.setTitle(held ? TITLE + " (held while the pointer moves)" : TITLE);
            repaint();
        });
        setViewportView(list);
        setBorder(title);
        model.addListener(new ModelListener() {
            @Override
            public void historyShown() {
                fitWidthFrom(0);
                rows.replaced();
                highlightReplayed();
            }

            @Override
            public void generationAdded(Generation generation) {
                fitWidthFrom(rows.getSize() - 1);
                rows.added();
            }

            @Override
            public void replayedChanged() {
                highlightReplayed();
            }
        });
    }

    /** One row: the generation and its fitness, two decimals as everywhere else, in fixed columns. */
    static String describe(Generation generation) {
        FitnessStats stats = generation.stats();
        String text = String.format(Locale.ROOT, "%4d  max %9.2f  mean %9.2f", generation.number(),
                stats.max(), stats.mean());
        return stats.failed() == 0 ? text : text + "  (" + stats.failed() + " failed)";
    }

    private Dimension rowSize(Object value) {
        return renderer.getListCellRendererComponent(list, value, 0, false, false).getPreferredSize();
    }

    /** Widens the rows to fit rows {@code from} onwards (from 0: fits all of them, narrower too). */
    private void fitWidthFrom(int from) {
        int size = rows.getSize();
        if (size == 0) {
            list.setFixedCellWidth(-1);
            return;
        }
        int widest = from == 0 ? 0 : list.getFixedCellWidth();
        for (int i = Math.max(0, from); i < size; i++) {
            widest = Math.max(widest, rowSize(rows.getElementAt(i)).width);
        }
        if (widest != list.getFixedCellWidth()) {
            list.setFixedCellWidth(widest);
        }
    }

    /** Whether the pointer, moving over the list, holds what is replayed still. */
    boolean held() {
        return hold.held();
    }

    JList<Generation> rows() {
        return list;
    }

    private void highlightReplayed() {
        int index = model.indexOf(model.replayedGeneration());
        quiet = true;
        try {
            if (index < 0) {
                list.clearSelection();
            } else {
                list.setSelectedIndex(index);
                list.ensureIndexIsVisible(index);
            }
        } finally {
            quiet = false;
        }
    }
}
