package net.geneticreanimation.gui;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.AbstractExecutorService;
import java.util.concurrent.TimeUnit;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.sim.RecordingLife;

/**
 * A {@link ViewerModel} driven by hand on the test's thread, without a display: its replay's
 * frame clock ticks when told, replays are simulated on the calling thread as they are chosen,
 * and a run "starts" without a thread, the test then telling the model what the run would
 * (its listener is kept). Everything else, files and simulation included, is the real thing.
 */
final class HandSteppedModel {
    final ViewerModel model;
    private final List<FrameClock> clocks = new ArrayList<>();
    private final List<Runnable> ticks = new ArrayList<>();
    /** The listener of the latest run started, as the run's thread would tell it. */
    EvolutionWorker.Listener run;
    final List<String> problems = new ArrayList<>();
    private boolean ticking;
    private boolean paused;
    private boolean stopped;

    HandSteppedModel() {
        RunControl control = new RunControl() {
            @Override
            public boolean paused() {
                return paused;
            }

            @Override
            public void setPaused(boolean pause) {
                paused = pause;
            }

            @Override
            public void stop() {
                stopped = true;
            }

            @Override
            public void awaitEnd() {
            }
        };
        RunControl.Starter starter = new RunControl.Starter() {
            @Override
            public RunControl start(EvolutionRun evolution, RecordingLife lives,
                                    EvolutionWorker.Listener listener) {
                run = listener;
                stopped = false;
                return control;
            }
        };
        model = new ViewerModel("test", starter, tick -> {
            ticks.add(tick);
            FrameClock clock = new FrameClock() {
                @Override
                public void start() {
                    ticking = true;
                }

                @Override
                public void stop() {
                    ticking = false;
                }

                @Override
                public void setDelay(int ms) {
                }
            };
            clocks.add(clock);
            return clock;
        }, new SameThread());
        model.addListener(new ModelListener() {
            @Override
            public void problem(String title, String message) {
                problems.add(title + ": " + message);
            }
        });
    }

    /** Whether the run was told to stop. */
    boolean stopped() {
        return stopped;
    }

    /** One frame, if the clock runs. */
    void tick() {
        if (ticking) {
            ticks.get(0).run();
        }
    }

    /** Frames until the replay shows its end (or {@code most} frames). */
    void playToEnd(int most) {
        for (int i = 0; i < most && !model.player().atEnd(); i++) {
            tick();
        }
    }

    /** Runs each task at once on the calling thread: a replay is simulated when it is chosen. */
    static final class SameThread extends AbstractExecutorService {
        private boolean shut;

        @Override
        public void execute(Runnable command) {
            command.run();
        }

        @Override
        public void shutdown() {
            shut = true;
        }

        @Override
        public List<Runnable> shutdownNow() {
            shut = true;
            return List.of();
        }

        @Override
        public boolean isShutdown() {
            return shut;
        }

        @Override
        public boolean isTerminated() {
            return shut;
        }

        @Override
        public boolean awaitTermination(long timeout, TimeUnit unit) {
            return true;
        }
    }
}
