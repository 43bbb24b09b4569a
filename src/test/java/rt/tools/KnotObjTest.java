package rt.tools;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** {@code rt generate knot N}: a closed tube, wound outwards, true unit normals, about N triangles. */
class KnotObjTest {
    @Test
    void theKnotIsAClosedTubeWoundOutwardsWithItsNormals() throws IOException {
        StringWriter w = new StringWriter();
        KnotObj.write(w, 3000);
        List<double[]> v = new ArrayList<>(), vn = new ArrayList<>();
        List<int[]> faces = new ArrayList<>();
        for (String line : w.toString().split("\n")) {
            String[] f = line.split(" ");
            switch (f[0]) {
                case "v" -> v.add(new double[] {Double.parseDouble(f[1]), Double.parseDouble(f[2]), Double.parseDouble(f[3])});
                case "vn" -> vn.add(new double[] {Double.parseDouble(f[1]), Double.parseDouble(f[2]), Double.parseDouble(f[3])});
                case "f" -> {
                    int[] c = new int[f.length - 1];
                    for (int i = 1; i < f.length; i++) {
                        String[] vv = f[i].split("//");
                        assertThat(vv[0]).isEqualTo(vv[1]); // each vertex its own normal
                        c[i - 1] = Integer.parseInt(vv[0]) - 1;
                    }
                    faces.add(c);
                }
                default -> { }
            }
        }
        assertThat(vn).hasSameSizeAs(v);
        assertThat(2 * faces.size()).isBetween(2700, 3300);
        for (double[] n : vn) assertThat(Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])).isCloseTo(1, within(1e-5));
        Map<Long, Integer> edges = new HashMap<>();
        for (int[] c : faces) {
            assertThat(c).hasSize(4);
            // wound counter-clockwise seen from outside: the facet normal agrees with the corners' normals
            double[] a = v.get(c[0]), b = v.get(c[1]), d = v.get(c[2]);
            double[] e1 = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2 = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
            double[] fn = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
            for (int k : c) {
                double[] n = vn.get(k);
                assertThat(fn[0] * n[0] + fn[1] * n[1] + fn[2] * n[2]).isPositive();
            }
            for (int k = 0; k < 4; k++) {
                int p = c[k], q = c[(k + 1) % 4];
                edges.merge(((long) Math.min(p, q) << 32) | Math.max(p, q), 1, Integer::sum);
            }
        }
        assertThat(edges.values()).allMatch(n -> n == 2); // closed: no seam where the tube meets itself
    }

    @Test
    void itStagesWithoutAWarning() throws IOException {
        StringWriter w = new StringWriter();
        KnotObj.write(w, 2000);
        java.nio.file.Path dir = java.nio.file.Files.createTempDirectory("knot");
        java.nio.file.Path obj = StagedScenes.write(dir, "knot.obj", w.toString());
        StagedScenes.Run r = StagedScenes.generate("obj", "--stage", obj.toString());
        assertThat(r.err()).isEmpty();
        StagedScenes.assertStagedWell(r.rts());
    }
}
