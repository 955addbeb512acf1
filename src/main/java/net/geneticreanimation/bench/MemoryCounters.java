package net.geneticreanimation.bench;

import java.lang.management.GarbageCollectorMXBean;
import java.lang.management.ManagementFactory;

/**
 * The JVM's own counters of memory work: bytes allocated by the current thread (HotSpot's
 * per-thread allocation counter) and collections so far; and the machine's load. A full collection
 * is one by a collector of the old generation ("G1 Old Generation", "MarkSweepCompact",
 * "PS MarkSweep" and the like). Stateless; thread-safe.
 */
public final class MemoryCounters {
    private MemoryCounters() {
    }

    /** Bytes allocated so far by the calling thread. */
    public static long allocatedByThisThread() {
        java.lang.management.ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        if (threads instanceof com.sun.management.ThreadMXBean hotspot && hotspot.isThreadAllocatedMemorySupported()) {
            return hotspot.getThreadAllocatedBytes(Thread.currentThread().getId());
        }
        throw new UnsupportedOperationException("this JVM does not count allocated bytes per thread");
    }

    /** Collections of any kind so far. */
    public static long collections() {
        long count = 0;
        for (GarbageCollectorMXBean gc : ManagementFactory.getGarbageCollectorMXBeans()) {
            count += Math.max(0, gc.getCollectionCount());
        }
        return count;
    }

    /** Full (old generation) collections so far. */
    public static long fullCollections() {
        long count = 0;
        for (GarbageCollectorMXBean gc : ManagementFactory.getGarbageCollectorMXBeans()) {
            if (isFull(gc.getName())) {
                count += Math.max(0, gc.getCollectionCount());
            }
        }
        return count;
    }

    /**
     * The machine's load average over the last minute (runnable processes, this one
     * included), or a negative number where the system does not say: other work on the
     * machine makes every figure noisier.
     */
    public static double systemLoadAverage() {
        return ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
    }

    /** CPU time this process has used so far, every thread together, in nanoseconds. */
    public static long processCpuNanos() {
        if (ManagementFactory.getOperatingSystemMXBean() instanceof com.sun.management.OperatingSystemMXBean os
                && os.getProcessCpuTime() >= 0) {
            return os.getProcessCpuTime();
        }
        throw new UnsupportedOperationException("this JVM does not report the process's CPU time");
    }

    static boolean isFull(String collectorName) {
        return collectorName.contains("Old") || collectorName.contains("MarkSweep")
                || collectorName.contains("Full");
    }
}
