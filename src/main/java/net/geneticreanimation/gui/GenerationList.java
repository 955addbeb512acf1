package net.geneticreanimation.gui;

import java.awt.Component;
import java.util.Locale;
import java.util.function.IntConsumer;
import javax.swing.BorderFactory;
import javax.swing.DefaultListCellRenderer;
import javax.swing.DefaultListModel;
import javax.swing.JList;
import javax.swing.JScrollPane;
import javax.swing.ListSelectionModel;
import net.geneticreanimation.evolution.FitnessStats;
import net.geneticreanimation.evolution.Generation;

/**
 * The finished generations of the run shown, newest last; choosing one asks for its best to
 * be replayed. Confined to the Event Dispatch Thread.
 */
final class GenerationList extends JScrollPane {
    private final DefaultListModel<Generation> model = new DefaultListModel<>();
    private final JList<Generation> list = new JList<>(model);
    private boolean quiet;

    /** @param onChosen told the number of a generation the user chose */
    GenerationList(IntConsumer onChosen) {
        list.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        list.setCellRenderer(new DefaultListCellRenderer() {
            @Override
            public Component getListCellRendererComponent(JList<?> l, Object value, int index, boolean selected,
                                                          boolean focus) {
                return super.getListCellRendererComponent(l, describe((Generation) value), index, selected, focus);
            }
        });
        list.addListSelectionListener(e -> {
            if (!quiet && !e.getValueIsAdjusting() && list.getSelectedValue() != null) {
                onChosen.accept(list.getSelectedValue().number());
            }
        });
        setViewportView(list);
        setBorder(BorderFactory.createTitledBorder("Generations"));
    }

    static String describe(Generation generation) {
        FitnessStats stats = generation.stats();
        String text = String.format(Locale.ROOT, "%3d   max %8.1f  mean %8.1f", generation.number(),
                stats.max(), stats.mean());
        return stats.failed() == 0 ? text : text + "  (" + stats.failed() + " failed)";
    }

    void add(Generation generation) {
        model.addElement(generation);
    }

    private int indexOf(int number) {
        for (int i = 0; i < model.size(); i++) {
            if (model.get(i).number() == number) {
                return i;
            }
        }
        return -1;
    }

    void clear() {
        model.clear();
    }

    /** Highlights generation {@code number} without telling anyone; -1 highlights none. */
    void highlight(int number) {
        quiet = true;
        try {
            int index = indexOf(number);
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
