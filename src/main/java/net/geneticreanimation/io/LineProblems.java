package net.geneticreanimation.io;

/**
 * Builds the exception for a problem on a line of a text file (0: the file as a whole), so one
 * parser serves a file read from disk and the same text held inline in the settings.
 */
@FunctionalInterface
interface LineProblems<E extends Exception> {
    E at(int line, String problem);
}
