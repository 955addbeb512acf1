package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.Graphics2D;
import java.awt.Graphics;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.Executor;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.DefaultComboBoxModel;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.render.BehaviourScatter;
import net.geneticreanimation.render.MapPainter;
import net.geneticreanimation.render.Palette;

/**
 * The map of behaviours (View > Map of behaviours, M): a map-elites run's archive as a heat map
 * of its elites' fitness over two of its descriptors, chosen above it; clicking a filled cell
 * replays its elite exactly, as the population view replays an individual. A novelty run's
 * archive is a scatter of its members' behaviours instead, a click on a point replaying its
 * life. It shows the newest generation's archive, and follows each new one while the run
 * evolves or is watched, until a generation is chosen elsewhere (the list, the chart): then that
 * generation's. A click on the map does not change which generation's map is shown. The archive
 * is read from the run's folder off the Event Dispatch Thread; the rest is confined to it.
 */
final class MapView extends JPanel {
    /** What the view shows: a map-elites run's map, or a novelty run's archive. */
    sealed interface Shown permits MapShown, ScatterShown {
        int generation();

        /** The run's descriptors, in its order. */
        List<String> descriptors();

        /** The descriptor along x, a position in {@link #descriptors}. */
        int x();

        int y();

        String caption();
    }

    /** What the view reads of a run folder. */
    interface Reader {
        /**
         * The map of generation {@code generation} of the run in {@code folder} whose generations
         * so far are {@code generations}, over descriptors {@code x} and {@code y} (positions in
         * the run's list; -1: the first two), or empty when the run keeps no map or archive.
         */
        Optional<Shown> read(Path folder, RunConfig config, List<Generation> generations, int generation, int x,
                                int y) throws IOException, InputFileException;
    }

    private final ViewerModel model;
    private final Reader reader;
    private final Executor reading;
    private final Consumer<Runnable> back;
    private final Canvas canvas = new Canvas();
    private final JComboBox<String> xChoice = new JComboBox<>();
    private final JComboBox<String> yChoice = new JComboBox<>();
    private final JPanel choices = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
    private Shown shown;
    /** What the canvas says when there is no map to draw. */
    private String note = "Reading the map...";
    /** The generation chosen elsewhere whose map is shown, or -1: the newest. */
    private int pinned = -1;
    private int x = -1;
    private int y = -1;
    /** Counts the reads asked for: a read's result is shown only if no later one was asked. */
    private long asked;
    /** True while a cell's elite is being replayed from here: the map stays on its generation. */
    private boolean picking;
    private boolean quiet;

    /**
     * @param reading where the archive is read (a thread of its own in the window)
     * @param back    how a read's result gets back to the Event Dispatch Thread
     */
    MapView(ViewerModel model, Reader reader, Executor reading, Consumer<Runnable> back) {
        super(new BorderLayout());
        this.model = model;
        this.reader = reader;
        this.reading = reading;
        this.back = back;
        setName("map");
        setBorder(BorderFactory.createTitledBorder("Map of behaviours"));
        xChoice.setName("map x");
        yChoice.setName("map y");
        choices.add(new JLabel("x"));
        choices.add(xChoice);
        choices.add(new JLabel("y"));
        choices.add(yChoice);
        xChoice.addActionListener(e -> chosen(xChoice.getSelectedIndex(), true));
        yChoice.addActionListener(e -> chosen(yChoice.getSelectedIndex(), false));
        canvas.setName("map cells");
        canvas.addMouseListener(new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                pick(e.getX(), e.getY());
            }
        });
        add(canvas, BorderLayout.CENTER);
        setPreferredSize(new Dimension(380, 300));
        setVisible(model.shows(View.MAP));
        model.addListener(new ModelListener() {
            @Override
            public void viewsChanged() {
                setVisible(model.shows(View.MAP));
                reload();
            }

            @Override
            public void historyShown() {
                pinned = -1;
                x = -1;
                y = -1;
                shown = null;
                reload();
            }

            @Override
            public void generationAdded(Generation generation) {
                if (pinned < 0) {
                    reload();
                }
            }

            @Override
            public void replayedChanged() {
                replayed();
            }

            @Override
            public void followChanged() {
                replayed();
            }
        });
    }

    /** The view in the window: the run folder's map read by {@link MapReading} on a thread that ends when idle. */
    static MapView inWindow(ViewerModel model) {
        java.util.concurrent.ThreadPoolExecutor reading = new java.util.concurrent.ThreadPoolExecutor(0, 1, 1,
                java.util.concurrent.TimeUnit.SECONDS, new java.util.concurrent.LinkedBlockingQueue<>(), task -> {
                    Thread thread = new Thread(task, "map-reader");
                    thread.setDaemon(true);
                    return thread;
                });
        return new MapView(model, MapReading::read, reading, javax.swing.SwingUtilities::invokeLater);
    }

    /** Something else is replayed: a generation chosen elsewhere pins the map to it; the cell replayed is outlined. */
    private void replayed() {
        if (!picking) {
            int next = model.followsNewest() || model.replayedGeneration() < 0 ? -1 : model.replayedGeneration();
            if (next != pinned) {
                pinned = next;
                reload();
            }
        }
        canvas.repaint();
    }

    /** The generation whose map is shown: the one pinned, else the newest; -1 if the run has none. */
    int generationShown() {
        if (pinned >= 0) {
            return pinned;
        }
        return model.generations().isEmpty() ? -1 : model.generations().get(model.generations().size() - 1).number();
    }

    /** Reads the map of the generation shown, off this thread; the latest read asked for is the one shown. */
    void reload() {
        if (!model.shows(View.MAP)) {
            return;
        }
        Path folder = model.runDirectory();
        RunConfig config = model.runConfig();
        int generation = generationShown();
        long request = ++asked;
        if (folder == null || config == null || generation < 0) {
            show(request, null, "No run shown.");
            return;
        }
        List<Generation> generations = List.copyOf(model.generations());
        int wantX = x;
        int wantY = y;
        reading.execute(() -> {
            Shown map = null;
            String why;
            try {
                map = reader.read(folder, config, generations, generation, wantX, wantY).orElse(null);
                why = map == null ? "This run searches with algorithm=" + config.ga().algorithm().key()
                        + ": a map-elites run keeps a map, a novelty run an archive." : "";
            } catch (IOException e) {
                why = "Cannot read the map of generation " + generation + ": " + e.getMessage();
            } catch (InputFileException e) {
                why = e.getMessage();
            }
            Shown read = map;
            String text = why;
            back.accept(() -> show(request, read, text));
        });
    }

    private void show(long request, Shown map, String why) {
        if (request != asked) {
            return;
        }
        shown = map;
        note = why;
        quiet = true;
        try {
            // The choice of descriptors is in the view only when there is one to make.
            boolean choose = map != null && map.descriptors().size() > 2;
            if (choose != (choices.getParent() == this)) {
                if (choose) {
                    add(choices, BorderLayout.NORTH);
                } else {
                    remove(choices);
                }
                revalidate();
            }
            if (map != null) {
                x = map.x();
                y = map.y();
                for (JComboBox<String> choice : List.of(xChoice, yChoice)) {
                    if (choice.getItemCount() != map.descriptors().size()) {
                        choice.setModel(new DefaultComboBoxModel<>(map.descriptors().toArray(new String[0])));
                    }
                }
                xChoice.setSelectedIndex(x);
                yChoice.setSelectedIndex(y);
            }
        } finally {
            quiet = false;
        }
        canvas.repaint();
    }

    /** A descriptor chosen above the map: along x or y; choosing the other axis's swaps them. */
    private void chosen(int descriptor, boolean alongX) {
        if (quiet || descriptor < 0 || shown == null) {
            return;
        }
        int other = alongX ? y : x;
        int before = alongX ? x : y;
        int nextX = alongX ? descriptor : descriptor == other ? before : other;
        int nextY = alongX ? descriptor == other ? before : other : descriptor;
        if (nextX != x || nextY != y) {
            x = nextX;
            y = nextY;
            reload();
        }
    }

    /** A click at ({@code px}, {@code py}) on the canvas: the elite of the cell there, if any, is replayed. */
    void pick(int px, int py) {
        if (shown == null) {
            return;
        }
        Optional<MapShown.Elite> picked;
        if (shown instanceof MapShown map) {
            picked = MapPainter.cellAt(map.grid(), canvas.getWidth(), canvas.getHeight(), px, py).flatMap(map::eliteAt);
        } else {
            ScatterShown scatter = (ScatterShown) shown;
            int k = BehaviourScatter.pointAt(scatter.xAxis(), scatter.yAxis(), canvas.getWidth(), canvas.getHeight(),
                    scatter.points(), px, py);
            picked = k < 0 ? Optional.empty() : Optional.of(scatter.members().get(k));
        }
        picked.ifPresent(elite -> {
            picking = true;
            try {
                model.chooseIndividual(elite.generation(), elite.index());
            } finally {
                picking = false;
            }
            canvas.repaint();
        });
    }

    /** The cell outlined: the one whose elite is replayed, if the map shown has it. */
    Optional<MapPainter.Cell> marked() {
        if (!(shown instanceof MapShown map) || model.replayedIndividual() < 0) {
            return Optional.empty();
        }
        return map.cellOf(model.replayedGeneration(), model.replayedIndividual());
    }

    /** The point outlined in a novelty run's archive: the one replayed, or -1. */
    int markedPoint() {
        if (!(shown instanceof ScatterShown scatter) || model.replayedIndividual() < 0) {
            return -1;
        }
        return scatter.pointOf(model.replayedGeneration(), model.replayedIndividual());
    }

    /** The map drawn now, or null (none, or an archive drawn). */
    MapShown shown() {
        return shown instanceof MapShown map ? map : null;
    }

    /** The novelty archive drawn now, or null. */
    ScatterShown scatter() {
        return shown instanceof ScatterShown scatter ? scatter : null;
    }

    /** What is written in place of a map, or empty. */
    String note() {
        return shown == null ? note : "";
    }

    JComponent canvas() {
        return canvas;
    }

    /** Draws the map, or the note. */
    private final class Canvas extends JComponent {
        @Override
        protected void paintComponent(Graphics g) {
            if (shown == null) {
                g.setColor(Palette.BACKGROUND);
                g.fillRect(0, 0, getWidth(), getHeight());
                g.setColor(Palette.LABEL);
                g.drawString(note, 8, 20);
                return;
            }
            if (shown instanceof MapShown map) {
                MapPainter.paint((Graphics2D) g, getWidth(), getHeight(), map.grid(), map.caption(),
                        marked().orElse(null));
            } else if (shown instanceof ScatterShown scatter) {
                BehaviourScatter.paint((Graphics2D) g, getWidth(), getHeight(), scatter.xAxis(), scatter.yAxis(),
                        scatter.points(), scatter.caption(), markedPoint());
            }
        }
    }
}
