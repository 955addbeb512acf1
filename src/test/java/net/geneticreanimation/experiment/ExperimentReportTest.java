package net.geneticreanimation.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingValues;
import net.geneticreanimation.io.SettingsFile;
import org.junit.jupiter.api.Test;

/** The report's arithmetic on made-up finished runs: each arm against the first, the counts, the bands. */
class ExperimentReportTest {
    private static final Arm HEAVY = new Arm("heavy", SettingValues.empty().with(Setting.GRAVITY, "600", "e:5"),
            List.of("gravity=600"));
    private static final Arm LIGHT = new Arm("light", SettingValues.empty().with(Setting.GRAVITY, "5", "e:7"),
            List.of("gravity=5"));
    private static final Experiment EXPERIMENT = new Experiment(Path.of("e.properties"), SettingsFile.defaults(),
            List.of(ResultsFixtures.BASE, HEAVY, LIGHT), new Seeds(1, 4), 2);

    private static ArmResult arm(Arm arm, double... finals) {
        List<RunResult> runs = new java.util.ArrayList<>();
        for (int i = 0; i < finals.length; i++) {
            runs.add(ResultsFixtures.run(i + 1, i == 0 ? "rolling" : "crawling", i == 1 ? 1 : 0, finals[i] / 2, finals[i]));
        }
        return new ArmResult(arm, runs, 4);
    }

    private static final ExperimentReport REPORT = new ExperimentReport(EXPERIMENT, List.of(
            arm(ResultsFixtures.BASE, 10, 20, 30, 40), arm(HEAVY, 50, 60, 70, 80), arm(LIGHT, 15, 25, 35)));

    @Test
    void eachArmIsComparedWithTheFirstAndTheirPValuesAdjustedTogether() {
        double[] base = {10, 20, 30, 40};
        double[] heavy = {50, 60, 70, 80};
        double[] light = {15, 25, 35};

        assertThat(REPORT.pValue(0)).isNaN();
        assertThat(REPORT.effect(0)).isNaN();
        assertThat(REPORT.pValue(1)).isEqualTo(Statistics.mannWhitneyP(heavy, base));
        assertThat(REPORT.effect(1)).isEqualTo(Statistics.varghaDelaneyA(heavy, base)).isEqualTo(1.0);
        assertThat(REPORT.effect(2)).isEqualTo(Statistics.varghaDelaneyA(light, base));
        double[] holm = Statistics.holm(new double[] {Double.NaN, REPORT.pValue(1), REPORT.pValue(2)});
        assertThat(REPORT.holmP(1)).isEqualTo(holm[1]).isGreaterThanOrEqualTo(REPORT.pValue(1));
        assertThat(REPORT.holmP(2)).isEqualTo(holm[2]);
    }

    @Test
    void theCountsAreOfFinishedRunsOfAllExpected() {
        assertThat(REPORT.finished()).isEqualTo(11);
        assertThat(REPORT.expected()).isEqualTo(12);
        assertThat(REPORT.markdown()).contains("Seeds 1-4, 2 generations per run, 3 arms; 11 of 12 runs finished"
                + " (the others are left out of everything below).")
                .contains("| light | gravity=5 | 3 of 4 |")
                .contains("## Each arm against base").contains("over the 2 comparisons");
    }

    @Test
    void theSummaryHasOneLinePerArmWithItsStatisticsAndGaits() {
        List<String> lines = REPORT.summaryCsv().lines().toList();

        assertThat(lines.get(0)).startsWith("arm,runs,expected_runs,median,q1,q3,min,max,failed_share,p_value,"
                + "holm_p_value,vargha_delaney_a,").contains("crawling").contains("rolling");
        assertThat(lines).hasSize(4);
        assertThat(lines.get(1)).startsWith("base,4,4,25.0," + Statistics.percentile(new double[] {10, 20, 30, 40}, 25)
                + "," + Statistics.percentile(new double[] {10, 20, 30, 40}, 75) + ",10.0,40.0,0.25,,,,");
        assertThat(lines.get(2)).startsWith("heavy,4,4,65.0,").contains(",1.0,");
    }

    @Test
    void theRunsTableHasOneLinePerFinishedRun() {
        List<String> lines = REPORT.runsCsv().lines().toList();

        assertThat(lines).hasSize(12).startsWith("arm,seed,generations,final_best,final_mean,failed_worms,gait");
        assertThat(lines.get(1)).isEqualTo("base,1,2,10.0,5.0,0,rolling");
        assertThat(lines.get(2)).isEqualTo("base,2,2,20.0,15.0,1,crawling");
    }

    @Test
    void theBandsAreEachGenerationsMedianAndQuartilesOfArmsWithRuns() {
        ExperimentReport report = new ExperimentReport(EXPERIMENT, List.of(arm(ResultsFixtures.BASE, 10, 20, 30, 40),
                new ArmResult(HEAVY, List.of(), 4), arm(LIGHT, 15, 25, 35)));

        assertThat(report.bands()).extracting(ExperimentReport.Band::name).containsExactly("base (4)", "light (3)");
        ExperimentReport.Band base = report.bands().get(0);
        assertThat(base.median()).containsExactly(12.5, 25);
        assertThat(base.low()[1]).isEqualTo(Statistics.percentile(new double[] {10, 20, 30, 40}, 25));
        assertThat(base.high()[1]).isEqualTo(Statistics.percentile(new double[] {10, 20, 30, 40}, 75));
    }
}
