package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.creature.TerrainFeature;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The terrain file: the documented example, the shipped terrains, and the one-line form run files keep. */
class TerrainFileTest {
    @TempDir
    Path temp;

    /** The example of docs/terrains.md, the ```terrain block. */
    static String documentedExample() throws Exception {
        String doc = Files.readString(Path.of("docs/terrains.md"));
        int start = doc.indexOf("```terrain\n") + "```terrain\n".length();
        return doc.substring(start, doc.indexOf("```", start));
    }

    @Test
    void theDocumentedExampleIsATerrainOfItsPointsAndGenerators() throws Exception {
        Path file = Files.writeString(temp.resolve("example.terrain"), documentedExample());

        Terrain terrain = TerrainFile.read(file);

        assertThat(terrain.name()).isEqualTo("example");
        assertThat(terrain.seed()).isEqualTo(42);
        assertThat(terrain.points()).hasSize(4);
        assertThat(terrain.features()).extracting(Terrain.Feature::kind)
                .containsExactly(TerrainFeature.HURDLE, TerrainFeature.HILLS);
        assertThat(terrain.groundYPx(150)).isEqualTo(175);
        assertThat(terrain.groundYPx(500)).isEqualTo(160);
        assertThat(terrain.groundYPx(452)).isEqualTo(152);
        assertThat(terrain.groundYPx(850)).isLessThan(160);
    }

    @Test
    void everyShippedTerrainReadsAndSaysWhatItTests() throws Exception {
        for (String name : TerrainFile.SHIPPED.subList(1, TerrainFile.SHIPPED.size())) {
            Path file = Path.of("config/terrains", name + ".terrain");
            assertThat(Files.readAllLines(file).get(0)).as(name).startsWith("# ");
            assertThat(TerrainFile.shipped(name)).as(name).isEqualTo(TerrainFile.read(file));
            assertThat(TerrainFile.shipped(name).isFlat()).isFalse();
        }
        assertThat(TerrainFile.shipped("flat")).isSameAs(Terrain.FLAT);
    }

    @Test
    void theOneLineFormReadsBackToTheSameTerrain() throws Exception {
        Terrain example = TerrainFile.read(Files.writeString(temp.resolve("example.terrain"), documentedExample()));

        String inline = TerrainFile.inline(example);

        assertThat(TerrainFile.isInline(inline)).isTrue();
        assertThat(TerrainFile.parseInline(inline, "run.properties:9")).isEqualTo(example);
        assertThat(TerrainFile.read(Files.writeString(temp.resolve("example.terrain"), TerrainFile.format(example))))
                .isEqualTo(example);
        for (String name : TerrainFile.SHIPPED.subList(1, TerrainFile.SHIPPED.size())) {
            Terrain shipped = TerrainFile.shipped(name);
            assertThat(TerrainFile.parseInline(TerrainFile.inline(shipped), "x")).isEqualTo(shipped);
        }
    }

    @Test
    void aBrokenOneLineTerrainNamesItsLineOfTheDefinition() {
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> TerrainFile.parseInline("mine: seed 1; slope grade 9",
                "run.properties:12")).isInstanceOf(InvalidSettingException.class)
                .hasMessage("run.properties:12: terrain mine, line 2 of its definition: slope grade must be in [-1, 1],"
                        + " was 9");
    }

    @Test
    void theTerrainSettingWritesFlatAsFlatAndAnyOtherTerrainWhole() throws Exception {
        SettingType.Ground type = new SettingType.Ground();
        assertThat(type.format(Terrain.FLAT)).isEqualTo("flat");
        Terrain hills = type.parse("terrain", "hills", "--terrain");
        assertThat(type.format(hills)).startsWith("hills: seed 1; hills amplitude 25 wavelength 400");
        assertThat(type.parse("terrain", type.format(hills), "run.properties:3")).isEqualTo(hills);
        assertThat(List.of(RunConfig.defaults().physics().habitat().terrain())).containsExactly(Terrain.FLAT);
    }
}
