package net.geneticreanimation.gui.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Optional;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.BodyDefinition.AngleLimits;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.io.BodyFile;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.statistics.Statistics;

/**
 * Random sequences of the editor's commands, with values sane and wild (NaN, infinities, huge,
 * negative, empty names), from an empty body or a shipped one, and undone and redone at random:
 * the draft always ends either a body (which its file reads back exactly) or flagged with a
 * problem, never an exception. Seeded, so a failure reproduces.
 */
class EditSequencePropertyTest {
    private static final int KINDS = 20;

    /** One command, its arguments drawn before the draft is known (indices are taken modulo its sizes). */
    record Step(int kind, int a, int b, double x, double y, double v) {
    }

    @Property(tries = 400, seed = "35")
    void anyEditSequenceEndsInABodyOrAFlaggedDraft(@ForAll("starts") String start, @ForAll("sequences") List<Step> steps) {
        BodyEditor editor = new BodyEditor(start.isEmpty() ? BodyDraft.empty("random")
                : BodyDraft.of(BodyFile.shipped(start), List.of()), Optional.empty());
        for (Step step : steps) {
            apply(editor, step);
        }
        BodyDraft draft = editor.draft();
        Optional<BodyDefinition> body = draft.body();

        assertThat(body.isPresent()).as("a body or a problem").isNotEqualTo(draft.problem().isPresent());
        Statistics.collect(body.isPresent() ? "body" : "flagged");
        // Both outcomes must come up often, or the property would say little.
        Statistics.coverage(coverage -> {
            coverage.check("body").percentage(p -> p > 5);
            coverage.check("flagged").percentage(p -> p > 5);
        });
        if (body.isPresent()) {
            assertThat(parsedBack(body.get())).isEqualTo(body.get());
        } else {
            BodyDefinition.Problem problem = draft.problem().get();
            assertThat(problem.message()).isNotBlank();
            int count = switch (problem.element()) {
                case PART -> draft.parts().size();
                case JOINT -> draft.joints().size();
                case TRACK, BODY -> 1;
            };
            assertThat(problem.index()).isBetween(0, Math.max(0, count));
        }
    }

    private static BodyDefinition parsedBack(BodyDefinition body) {
        try {
            return BodyFile.parseInline(BodyFile.inline(body), "test");
        } catch (net.geneticreanimation.io.InvalidSettingException e) {
            throw new AssertionError(e.getMessage(), e);
        }
    }

    private static void apply(BodyEditor editor, Step s) {
        BodyDraft d = editor.draft();
        int parts = d.parts().size();
        int joints = d.joints().size();
        int i = parts == 0 ? -1 : Math.floorMod(s.a(), parts);
        int k = parts == 0 ? -1 : Math.floorMod(s.b(), parts);
        int j = joints == 0 ? -1 : Math.floorMod(s.a(), joints);
        Selection some = new Selection(parts == 0 ? List.of() : List.of(i, k), joints == 0 ? List.of() : List.of(j));
        switch (s.kind()) {
            case 0, 1 -> editor.edit(x -> x.addPart(Math.abs(s.v()) % 60, Math.abs(s.v()) % 25 + 2, s.x(), s.y()));
            case 2 -> editor.edit(x -> x.move(some, s.x() / 50, s.y() / 50));
            case 3 -> editor.undo();
            case 4 -> editor.redo();
            case 5 -> editor.edit(x -> x.mirror(some));
            case 6 -> editor.edit(x -> x.duplicate(some, s.v(), -s.v()));
            case 7 -> editor.edit(x -> x.delete(some));
            default -> {
            }
        }
        if (i < 0) {
            return;
        }
        switch (s.kind()) {
            case 8 -> editor.edit(x -> x.addJoint(i, k, s.x(), s.y()));
            case 9 -> editor.edit(x -> x.placePart(i, s.x(), s.y()));
            case 10 -> editor.edit(x -> x.resizePart(i, s.x(), s.v()));
            case 11 -> editor.edit(x -> x.rotatePart(i, s.v()));
            case 12 -> editor.edit(x -> x.densityOf(i, s.v()));
            case 13 -> editor.edit(x -> x.renamePart(i, s.b() % 3 == 0 ? "" : s.b() % 3 == 1 ? "p0" : "leg-" + s.a()));
            case 14 -> editor.edit(x -> x.track(k));
            case 15 -> editor.gesture(d.placePart(i, d.parts().get(i).xPx() + s.v(), d.parts().get(i).yPx()));
            default -> {
            }
        }
        if (j < 0) {
            return;
        }
        switch (s.kind()) {
            case 16 -> editor.edit(x -> x.placeJoint(j, s.x(), s.y()));
            case 17 -> editor.edit(x -> x.drive(j, s.b() % 5 == 0 ? Optional.empty()
                    : Optional.of(JointKind.values()[Math.floorMod(s.b(), JointKind.values().length)])));
            case 18 -> editor.edit(x -> x.limits(j, s.b() % 2 == 0 ? Optional.empty()
                    : Optional.of(new AngleLimits(s.x(), s.v()))));
            case 19 -> editor.edit(x -> x.renameJoint(j, "j" + Math.floorMod(s.b(), 4)));
            default -> {
            }
        }
    }

    @Provide
    Arbitrary<String> starts() {
        return Arbitraries.of("", "", "quadruped", "biped", "worm", "starfish");
    }

    @Provide
    Arbitrary<List<Step>> sequences() {
        Arbitrary<Double> coordinate = Arbitraries.frequencyOf(
                net.jqwik.api.Tuple.of(6, Arbitraries.integers().between(-400, 200).map(Integer::doubleValue)),
                net.jqwik.api.Tuple.of(3, Arbitraries.doubles().between(-500, 500)),
                net.jqwik.api.Tuple.of(1, Arbitraries.of(Double.NaN, Double.POSITIVE_INFINITY,
                        Double.NEGATIVE_INFINITY, -0.0, 1e300, -1e-300, Math.PI, -Math.PI)));
        Arbitrary<Step> step = Combinators.combine(Arbitraries.integers().between(0, KINDS - 1),
                Arbitraries.integers().between(-3, 20), Arbitraries.integers().between(-3, 20), coordinate,
                coordinate, coordinate).as(Step::new);
        return step.list().ofMinSize(0).ofMaxSize(60);
    }
}
