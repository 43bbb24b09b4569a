package rt.parse;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import rt.parse.Diagnostic.Severity;
import rt.scene.Scene;

/**
 * Model instancing from hostile input: a chain of models far deeper than any real scene must
 * not overflow the stack, and a few lines that double the placed copies at every level
 * must not expand to 2^k copies (RTS-SPEC §4 says nothing about limits; these are ours,
 * documented in docs/robustness.md).
 */
class HostileNestingTest {
    @Test
    void aChainOfModelsDeeperThanTheLimitIsCutWithAnErrorNotAStackOverflow() {
        int depth = 20_000;
        StringBuilder sb = new StringBuilder("vv 0 0 -5 0.5 0 0\nso m0\nss 0\neo h\n");
        for (int i = 1; i <= depth; i++) sb.append("so m").append(i).append("\nio m").append(i - 1).append("\neo h\n");
        sb.append("io m").append(depth).append('\n');
        ReadResult r = SceneReader.read(sb.toString());
        assertThat(r.diagnostics()).isNotEmpty().allSatisfy(d -> {
            assertThat(d.severity()).isEqualTo(Severity.ERROR);
            assertThat(d.text()).contains("nests models more than " + SceneResolver.MAX_NESTING + " deep");
        });
        assertThat(height(r.scene().root())).isLessThanOrEqualTo(SceneResolver.MAX_NESTING);
    }

    @Test
    void aChainAtTheLimitIsKeptWhole() {
        int depth = SceneResolver.MAX_NESTING;
        StringBuilder sb = new StringBuilder("vv 0 0 -5 0.5 0 0\nso m0\nss 0\neo h\n");
        for (int i = 1; i < depth; i++) sb.append("so m").append(i).append("\nio m").append(i - 1).append("\neo h\n");
        sb.append("io m").append(depth - 1).append('\n');
        ReadResult r = SceneReader.read(sb.toString());
        assertThat(r.diagnostics()).isEmpty();
        assertThat(r.scene().root().placedSurfaceCount()).isEqualTo(1);
        assertThat(height(r.scene().root())).isEqualTo(SceneResolver.MAX_NESTING);
        // one level more is refused
        ReadResult over = SceneReader.read(sb + "so top\nio m" + (depth - 1) + "\neo x\n");
        assertThat(over.diagnostics()).hasSize(1);
    }

    @Test
    void doublingInstancesOfASphereAreKeptWholeAndSaySoNothing() {
        // 60 models each placing the one before twice: 2⁶⁰ spheres from 241 lines, resolved model by model
        StringBuilder sb = new StringBuilder("vv 0 0 -5 0.5 0 0\nso m0\nss 0\neo h\n");
        for (int i = 1; i <= 60; i++) sb.append("so m").append(i).append("\nio m").append(i - 1).append("\nio m").append(i - 1).append("\neo h\n");
        sb.append("io m60\n");
        ReadResult r = SceneReader.read(sb.toString());
        assertThat(r.diagnostics()).isEmpty();
        assertThat(r.scene().root().placedSurfaceCount()).isEqualTo(1L << 60);
    }

    @Test
    void placedCountsHoldAtTheLargestLongRatherThanWrap() {
        StringBuilder sb = new StringBuilder("vv 0 0 -5 0.5 0 0\nso m0\nss 0\neo h\n");
        for (int i = 1; i <= 70; i++) sb.append("so m").append(i).append("\nio m").append(i - 1).append("\nio m").append(i - 1).append("\neo h\n");
        sb.append("io m70\n");
        assertThat(SceneReader.read(sb.toString()).scene().root().placedSurfaceCount()).isEqualTo(Long.MAX_VALUE);
    }

    @Test
    void doublingPlanesStopAtThePlaneLimitWithOneMessagePerModel() {
        StringBuilder sb = new StringBuilder("vv 0 0 -5 0 1 0\nso m0\nps 0\neo h\n");
        for (int i = 1; i <= 60; i++) sb.append("so m").append(i).append("\nio m").append(i - 1).append("\nio m").append(i - 1).append("\neo h\n");
        sb.append("io m60\n");
        ReadResult r = SceneReader.read(sb.toString());
        // m13 is the first to refuse (2^12 planes in each m12); the instances above it are all kept, without planes beyond the limit
        assertThat(r.diagnostics()).hasSize(60 - 12).allSatisfy(d -> assertThat(d.text()).contains("over the limit of "
                + Scene.MAX_PLACED_PLANES + " planes").contains("placed without its planes"));
        assertThat(r.diagnostics()).extracting(d -> d.line()).doesNotHaveDuplicates();
        assertThat(r.scene().root().placedPlaneCount()).isEqualTo(Scene.MAX_PLACED_PLANES);
        assertThat(r.scene().root().placedSurfaceCount()).isEqualTo(Scene.MAX_PLACED_PLANES);
        assertThat(height(r.scene().root())).isEqualTo(61);
    }

    @Test
    void anInstanceOverThePlaneLimitStillPlacesItsSpheresAndOneMessageNamesItsLines() {
        // m0: a sphere and a plane; m1 places m0 2^12 + 3 times: the last three without their plane
        int n = (int) Scene.MAX_PLACED_PLANES + 3;
        StringBuilder sb = new StringBuilder("vv 0 0 -5 0 1 0\nso m0\nss 0\nps 0\neo h\nso m1\n");
        for (int i = 0; i < n; i++) sb.append("tx 0.01 0 0\nio m0\n");
        sb.append("eo h\nio m1\n");
        ReadResult r = SceneReader.read(sb.toString());
        int firstRefused = 6 + 2 * (n - 3) + 2; // line of the io after the 2^12 that fit
        assertThat(r.diagnostics()).singleElement().satisfies(d -> {
            assertThat(d.severity()).isEqualTo(Severity.ERROR);
            assertThat(d.line()).isEqualTo(firstRefused);
            assertThat(d.text()).contains("'m0' would place 1 more planes").contains("placed without its planes")
                    .contains("2 later io lines that would pass it too (" + (firstRefused + 2) + ", " + (firstRefused + 4) + ")");
        });
        assertThat(r.scene().root().placedPlaneCount()).isEqualTo(Scene.MAX_PLACED_PLANES);
        assertThat(r.scene().root().placedSurfaceCount()).isEqualTo(n + Scene.MAX_PLACED_PLANES);
    }

    @Test
    void aMeshPlacedManyTimesCountsOneCopyPerPlacementNotPerTriangle() {
        // 2000 triangles placed 40×40 times: 3.2·10⁶ placed triangles but 1600 copies, well inside the limit
        StringBuilder sb = new StringBuilder("so tile\n");
        for (int i = 0; i < 2000; i++) sb.append("vv ").append(i).append(" 0 0 0 0 0\nvv ").append(i).append(" 1 0 0 0 0\nvv ")
                .append(i + 1).append(" 0 0 0 0 0\nts ").append(3 * i).append(' ').append(3 * i + 1).append(' ')
                .append(3 * i + 2).append('\n');
        sb.append("eo h\n");
        for (int x = 0; x < 40; x++) for (int z = 0; z < 40; z++) sb.append("tx ").append(x).append(" 0 ").append(z).append("\nio tile\nix\n");
        ReadResult r = SceneReader.read(sb.toString());
        assertThat(r.diagnostics()).isEmpty();
        assertThat(r.scene().root().placedSurfaceCount()).isEqualTo(3_200_000L);
    }

    /** How deep instances nest below g, each model measured once (a doubling chain shares its models). */
    private static int height(rt.scene.Group g) { return height(g, new java.util.IdentityHashMap<>()); }

    private static int height(rt.scene.Group g, java.util.Map<rt.scene.Group, Integer> known) {
        Integer k = known.get(g);
        if (k != null) return k;
        int h = 0;
        for (rt.scene.Instance i : g.instances()) h = Math.max(h, 1 + height(i.model(), known));
        known.put(g, h);
        return h;
    }
}
