package net.geneticreanimation.gui;

import java.nio.file.Path;

/**
 * Which run the window shows: each run shown (started, continued, opened, or a genome opened
 * on its own) gets the next serial, so two showings of the same folder are still two runs, and
 * a replay belongs to the run shown only if its identity equals the shown one. Immutable.
 *
 * @param serial how many runs the window had shown before this one
 * @param folder the run folder, or null for a genome opened on its own
 */
record RunIdentity(int serial, Path folder) {
    /** The folder's name, to name the run in a caption; empty for a genome on its own. */
    String name() {
        return folder == null || folder.getFileName() == null ? "" : folder.getFileName().toString();
    }
}
