package net.geneticreanimation.bench;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class MemoryCountersTest {
    @Test
    void countsTheBytesThisThreadAllocates() {
        long before = MemoryCounters.allocatedByThisThread();
        byte[] block = new byte[1 << 20];
        long after = MemoryCounters.allocatedByThisThread();
        assertThat(block).hasSize(1 << 20);
        assertThat(after - before).isGreaterThanOrEqualTo(1 << 20);
    }

    @Test
    void fullCollectionsAreThoseOfTheOldGenerationCollectors() {
        assertThat(MemoryCounters.isFull("G1 Old Generation")).isTrue();
        assertThat(MemoryCounters.isFull("MarkSweepCompact")).isTrue();
        assertThat(MemoryCounters.isFull("PS MarkSweep")).isTrue();
        assertThat(MemoryCounters.isFull("G1 Young Generation")).isFalse();
        assertThat(MemoryCounters.isFull("Copy")).isFalse();
    }
}
