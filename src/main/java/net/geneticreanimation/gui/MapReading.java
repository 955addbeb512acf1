package net.geneticreanimation.gui;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Optional;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.RunConfig;

/** The map view's reading of a run folder's archive. Stateless. */
final class MapReading {
    private MapReading() {
    }

    /** See {@link MapView.Reader#read}. */
    static Optional<MapShown> read(Path folder, RunConfig config, int generation, int x, int y)
            throws IOException, InputFileException {
        return Optional.empty();
    }
}
