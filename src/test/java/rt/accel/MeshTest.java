package rt.accel;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import rt.parse.SceneReader;
import rt.scene.Scene;
import rt.scene.Triangles;
import rt.scene.Vertices;

/**
 * A mesh's own arrays: each corner's position is its scene vertex's, each vertex it uses is
 * in it once, and the scratch map it shares with the other meshes is all −1 again after it
 * (the vertices are counted first, marked, and the marks undone by the renumbering).
 */
class MeshTest {
    /** Two meshes (two CMTs) that share vertices 2 and 3; vertex 6 is used by none. */
    static final String SCENE = """
            vv 0 0 0 0 0 1
            vv 1 0 0 0 0 1
            vv 0 1 0 0 0 1
            vv 1 1 0 0 0 1
            vv 2 0 0 0 0 1
            vv 2 1 0.5 0 0 1
            vv 9 9 9 0 0 1
            ts 0 1 2
            ts 1 3 2
            ts 1 4 3
            tx 0 0 1
            ts 2 3 5
            ts 3 4 5
            ts 5 4 3
            """;

    @Test
    void cornersAreTheirVerticesPositionsAndScratchIsRestored() {
        Scene s = SceneReader.read(SCENE).scene();
        Vertices v = s.vertices();
        List<Triangles> all = s.root().triangles();
        assertThat(all).hasSize(2);
        int[] scratch = new int[v.count()];
        Arrays.fill(scratch, -1);
        for (int treeAt : new int[] {1, Integer.MAX_VALUE}) { // with a tree (reordered) and without
            for (Triangles t : all) {
                Mesh m = new Mesh(v, t, treeAt, scratch);
                assertThat(scratch).containsOnly(-1);
                Set<Integer> used = new HashSet<>();
                for (int i = 0; i < t.count(); i++) for (int k = 0; k < 3; k++) used.add(t.corner(i, k));
                assertThat(m.sceneVertex).doesNotHaveDuplicates().hasSize(used.size());
                assertThat(m.positions).hasSize(3 * used.size());
                for (int i = 0; i < m.count; i++) {
                    for (int k = 0; k < 3; k++) {
                        int sv = t.corner(m.original(i), k), at = m.corners[3 * i + k];
                        assertThat(m.sceneVertex[at / 3]).isEqualTo(sv);
                        for (int c = 0; c < 3; c++) assertThat(m.positions[at + c]).isEqualTo(v.component(sv, c));
                    }
                }
            }
        }
    }
}
