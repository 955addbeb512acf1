package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.util.Optional;
import javax.swing.BorderFactory;
import javax.swing.JComponent;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTabbedPane;
import javax.swing.JTable;
import javax.swing.ListSelectionModel;
import javax.swing.table.AbstractTableModel;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.render.PopulationPainter;

/**
 * The population at a glance (View > Population, P): the fitness histogram of the generation
 * replayed (or the newest), and every one of its individuals, fittest first, as a thumbnail of
 * its own body ({@link PopulationGrid}) and as a table row (rank, number in the generation's
 * file, fitness, the gait once the individual has been replayed to its end, and the body's
 * size when the body evolves). Clicking a thumbnail or a row
 * replays that individual exactly. All of it is read from the run's files: nothing is
 * simulated here. Confined to the Event Dispatch Thread.
 */
final class PopulationView extends JPanel {
    private final ViewerModel model;
    private final Histogram histogram = new Histogram();
    private final PopulationGrid grid;
    private final Rows table = new Rows();
    private final JTable rowsTable = new JTable(table);
    private PopulationRows rows;
    private RunIdentity rowsOf;
    /** The gaits known of the rows' individuals, by rank: those replayed to their end here. */
    private final java.util.Map<Integer, String> gaits = new java.util.HashMap<>();
    private boolean quiet;

    PopulationView(ViewerModel model) {
        super(new BorderLayout());
        this.model = model;
        setName("population");
        setBorder(BorderFactory.createTitledBorder("Population"));
        grid = new PopulationGrid(rank -> pick(rank));
        histogram.setPreferredSize(new Dimension(300, 84));
        rowsTable.setName("population table");
        rowsTable.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        rowsTable.setAutoCreateRowSorter(false);
        rowsTable.getSelectionModel().addListSelectionListener(e -> {
            if (!quiet && !e.getValueIsAdjusting() && rowsTable.getSelectedRow() >= 0) {
                pick(rowsTable.getSelectedRow());
            }
        });
        JTabbedPane tabs = new JTabbedPane();
        JScrollPane gridScroll = new JScrollPane(grid);
        gridScroll.getVerticalScrollBar().setUnitIncrement(PopulationPainter.CELL_HEIGHT / 2);
        tabs.addTab("Thumbnails", gridScroll);
        tabs.addTab("Table", new JScrollPane(rowsTable));
        add(histogram, BorderLayout.NORTH);
        add(tabs, BorderLayout.CENTER);
        setPreferredSize(new Dimension(380, 300));
        model.player().addStateListener(this::noteGait);
        model.addListener(new ModelListener() {
            @Override
            public void viewsChanged() {
                refresh();
            }

            @Override
            public void historyShown() {
                refresh();
            }

            @Override
            public void replayedChanged() {
                refresh();
            }

            @Override
            public void generationAdded(Generation generation) {
                refresh();
            }
        });
    }

    /** The generation shown: the one replayed, else the newest. */
    private Optional<Generation> shownGeneration() {
        int replayed = model.replayedGeneration();
        if (replayed >= 0) {
            return model.generation(replayed);
        }
        return model.generations().isEmpty() ? Optional.empty()
                : Optional.of(model.generations().get(model.generations().size() - 1));
    }

    private void refresh() {
        if (!model.shows(View.POPULATION)) {
            return;
        }
        Optional<Generation> generation = shownGeneration();
        if (generation.isEmpty() || model.runConfig() == null) {
            rows = null;
        } else if (rows == null || rows.generation() != generation.get().number()
                || !model.runIdentity().equals(rowsOf)) {
            rows = PopulationRows.of(generation.get(), model.runConfig().blueprint());
            rowsOf = model.runIdentity();
            gaits.clear();
            table.fireTableStructureChanged();
        }
        int marked = rows == null || model.replayedGeneration() != rows.generation() || model.replayedIndividual() < 0
                ? -1 : rows.ranks().rankOf(model.replayedIndividual());
        grid.show(rows, marked);
        histogram.repaint();
        quiet = true;
        try {
            if (marked >= 0 && marked < rowsTable.getRowCount()) {
                rowsTable.setRowSelectionInterval(marked, marked);
            } else {
                rowsTable.clearSelection();
            }
        } finally {
            quiet = false;
        }
    }

    /**
     * Once the individual replayed has been replayed to its end, its gait is known: read from
     * the replay's recorded steps (nothing is simulated again), and shown in its row.
     */
    private void noteGait() {
        net.geneticreanimation.sim.ReplayTrack track = model.player().track();
        if (rows == null || track == null || !track.complete() || model.replayedIndividual() < 0
                || model.replayedGeneration() != rows.generation() || model.runConfig() == null) {
            return;
        }
        int rank = rows.ranks().rankOf(model.replayedIndividual());
        if (gaits.containsKey(rank)) {
            return;
        }
        net.geneticreanimation.sim.Gait gait = new net.geneticreanimation.sim.Gait(track.frame(0).body(),
                model.runConfig().blueprint().body(), model.runConfig().physics().joint());
        for (int step = 0; step <= track.lastStep(); step++) {
            gait.observe(track.frame(step).pose());
        }
        gaits.put(rank, gait.name());
        table.fireTableRowsUpdated(rank, rank);
    }

    /** The gait shown for the row ranked {@code rank}, or empty until it is known. */
    String gaitOf(int rank) {
        return gaits.getOrDefault(rank, "");
    }

    private void pick(int rank) {
        if (rows != null && rank >= 0 && rank < rows.size()) {
            model.chooseIndividual(rows.generation(), rows.indexAt(rank));
        }
    }

    /** What the view lists now, or null. */
    PopulationRows rows() {
        return rows;
    }

    PopulationGrid grid() {
        return grid;
    }

    JTable table() {
        return rowsTable;
    }

    /** The histogram of the generation shown. */
    private final class Histogram extends JComponent {
        @Override
        protected void paintComponent(Graphics g) {
            if (rows == null) {
                g.setColor(net.geneticreanimation.render.Palette.BACKGROUND);
                g.fillRect(0, 0, getWidth(), getHeight());
                return;
            }
            int marked = model.replayedIndividual() >= 0 && model.replayedGeneration() == rows.generation()
                    ? rows.ranks().rankOf(model.replayedIndividual()) : -1;
            int bins = Math.max(5, Math.min(40, (int) Math.round(Math.sqrt(rows.size()) * 2)));
            PopulationPainter.paintHistogram((Graphics2D) g, getWidth(), getHeight(), rows.fitness(), bins,
                    marked >= 0 ? rows.fitness()[marked] : Double.NaN);
        }
    }

    /** The table's rows: rank, number, fitness, and size when the body evolves. */
    private final class Rows extends AbstractTableModel {
        @Override
        public int getRowCount() {
            return rows == null ? 0 : rows.size();
        }

        @Override
        public int getColumnCount() {
            return rows != null && rows.evolves() ? 5 : 4;
        }

        @Override
        public String getColumnName(int column) {
            return new String[] {"rank", "#", "fitness", "gait", "body size"}[column];
        }

        @Override
        public Object getValueAt(int row, int column) {
            double fitness = rows.fitness()[row];
            return switch (column) {
                case 0 -> row + 1;
                case 1 -> rows.indexAt(row);
                case 2 -> Double.isNaN(fitness) ? "broke" : String.format(java.util.Locale.ROOT, "%.2f", fitness);
                case 3 -> gaitOf(row);
                default -> rows.size(row);
            };
        }
    }
}
