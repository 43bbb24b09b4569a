package rt.accel;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import org.junit.jupiter.api.Test;
import rt.parse.SceneReader;

class IntersectorTest {
    static SceneGeometry geometry(String text) {
        return SceneGeometry.of(SceneReader.read(text).scene());
    }

    static final double INF = Double.POSITIVE_INFINITY;

    @Test
    void sphereHitIsTheNearRootAndTheFarOneFromInside() {
        SceneGeometry g = geometry("vv 0 0 -10 2 0 0\nss 0\n");
        Intersector x = new Intersector(g, null);
        Hit h = new Hit();
        // from the origin along −z (direction length 2: t is in units of the direction)
        assertThat(x.nearest(0, 0, 0, 0, 0, -2, 0, INF, h)).isTrue();
        assertThat(h.kind).isEqualTo(Hit.SPHERE);
        assertThat(h.t).isCloseTo(4, within(1e-12)); // hits z = −8
        // from the centre: only the far root counts
        assertThat(x.nearest(0, 0, -10, 1, 0, 0, 0, INF, h)).isTrue();
        assertThat(h.t).isCloseTo(2, within(1e-12));
        // missing by a little
        assertThat(x.nearest(0, 2.0001, 0, 0, 0, -1, 0, INF, h)).isFalse();
    }

    @Test
    void aTangentRayHitsTheSphere() {
        SceneGeometry g = geometry("vv 0 0 -10 2 0 0\nss 0\n");
        Intersector x = new Intersector(g, null);
        Hit h = new Hit();
        assertThat(x.nearest(0, 2, 0, 0, 0, -1, 0, INF, h)).isTrue();
        assertThat(h.t).isCloseTo(10, within(1e-6));
    }

    @Test
    void aSphereUnderANonUniformTransformIsTheExactEllipsoid() {
        // unit sphere scaled by (3, 1, 1) then moved to z = −10: the x semi-axis is 3
        SceneGeometry g = geometry("tx 0 0 -10\nhx 3 0 0 0 0 1 0 0 0 0 1 0\nvv 0 0 0 1 0 0\nss 0\n");
        Intersector x = new Intersector(g, null);
        Hit h = new Hit();
        assertThat(x.nearest(-20, 0, -10, 1, 0, 0, 0, INF, h)).isTrue();
        assertThat(h.t).isCloseTo(17, within(1e-12));
        assertThat(x.nearest(2.9, 0, 0, 0, 0, -1, 0, INF, h)).isTrue();
        assertThat(x.nearest(0, 1.01, 0, 0, 0, -1, 0, INF, h)).isFalse();
    }

    @Test
    void triangleHitGivesBarycentricWeights() {
        SceneGeometry g = geometry("vv 0 0 -5 0 0 0\nvv 4 0 -5 0 0 0\nvv 0 4 -5 0 0 0\nts 0 1 2\n");
        Intersector x = new Intersector(g, null);
        Hit h = new Hit();
        assertThat(x.nearest(1, 2, 0, 0, 0, -1, 0, INF, h)).isTrue();
        assertThat(h.kind).isEqualTo(Hit.TRIANGLE);
        assertThat(h.t).isCloseTo(5, within(1e-12));
        assertThat(h.wa).isCloseTo(0.25, within(1e-12));
        assertThat(h.wb).isCloseTo(0.25, within(1e-12));
        assertThat(h.wc).isCloseTo(0.5, within(1e-12));
        assertThat(x.nearest(3, 3, 0, 0, 0, -1, 0, INF, h)).isFalse();
        // a ray in the triangle's plane misses it, without NaN trouble
        assertThat(x.nearest(-1, 1, -5, 1, 0, 0, 0, INF, h)).isFalse();
    }

    @Test
    void aRayThroughASharedEdgeHitsOneOfTheTriangles() {
        SceneGeometry g = geometry("vv 0 0 -5 0 0 0\nvv 1 0 -5 0 0 0\nvv 1 1 -5 0 0 0\nvv 0 1 -5 0 0 0\nts 0 1 2\nts 2 3 0\n");
        Intersector x = new Intersector(g, null);
        Hit h = new Hit();
        for (int i = 0; i <= 100; i++) {
            double u = i / 100.0; // aim at (u, u, −5) on the diagonal both triangles share
            assertThat(x.nearest(0.3, 0.2, 0, u - 0.3, u - 0.2, -5, 0, INF, h)).as("ray %d", i).isTrue();
        }
    }

    @Test
    void planeHitAndParallelMiss() {
        SceneGeometry g = geometry("vv 0 -1 0 0 2 0\nps 0\n");
        Intersector x = new Intersector(g, null);
        Hit h = new Hit();
        assertThat(x.nearest(0, 0, 0, 0, -1, -1, 0, INF, h)).isTrue();
        assertThat(h.kind).isEqualTo(Hit.PLANE);
        assertThat(h.t).isCloseTo(1, within(1e-15));
        assertThat(x.nearest(0, 0, 0, 1, 0, 0, 0, INF, h)).isFalse();
        assertThat(x.nearest(0, 0, 0, 0, 1, 0, 0, INF, h)).isFalse();
    }

    @Test
    void aSurfaceAtAPlanesVeryDistanceWinsOverThePlaneAndOneBeyondItLoses() {
        // the plane y = −1, a triangle lying in it, one below it, a sphere above it; the planes
        // bound the search of the rest, which must still take a surface at the plane's t
        SceneGeometry g = geometry("vv 0 -1 0 0 2 0\nps 0\n"
                + "vv -1 -1 -3 0 0 0\nvv 1 -1 -3 0 0 0\nvv 0 -1 0 0 0 0\nts 1 2 3\n"
                + "vv -1 -2 -3 0 0 0\nvv 1 -2 -3 0 0 0\nvv 0 -2 0 0 0 0\nts 4 5 6\n"
                + "vv 3 -0.5 -2 0.2 0 0\nss 7\n");
        Intersector x = new Intersector(g, null);
        Hit h = new Hit();
        assertThat(x.nearest(0, 0, 0, 0, -1, -2, 0, INF, h)).isTrue(); // meets y = −1 at t = 1 exactly, inside the triangle
        assertThat(h.t).isEqualTo(1);
        assertThat(h.kind).as("the coplanar triangle, as when the planes were tested last").isEqualTo(Hit.TRIANGLE);
        assertThat(x.nearest(0, 0, 0, 2, -1, -2, 0, INF, h)).isTrue(); // outside the triangle: the plane, not the one below
        assertThat(h.kind).isEqualTo(Hit.PLANE);
        assertThat(x.nearest(0, 0, 0, 3, -0.5, -2, 0, INF, h)).isTrue(); // the sphere before the plane
        assertThat(h.kind).isEqualTo(Hit.SPHERE);
        assertThat(x.nearest(0, 0, 0, 0, -1, -2, 0, 0.5, h)).as("nothing before tMax").isFalse();
    }

    @Test
    void occlusionRespectsTheOpenInterval() {
        SceneGeometry g = geometry("vv 0 0 -10 1 0 0\nss 0\n");
        Intersector x = new Intersector(g, null);
        assertThat(x.occluded(0, 0, 0, 0, 0, -10, 0, 1)).isTrue();   // surface at t = 0.9
        assertThat(x.occluded(0, 0, 0, 0, 0, -10, 0, 0.9)).isFalse(); // exactly at tMax: outside
        assertThat(x.occluded(0, 0, 0, 0, 0, -10, 0.95, 1)).isFalse(); // tMin past the near hit, far one at 1.1
    }

    @Test
    void theBvhFindsExactlyWhatALinearSearchFinds() {
        StringBuilder s = new StringBuilder();
        Random rnd = new Random(7);
        int v = 0;
        for (int i = 0; i < 300; i++) {
            double cx = rnd.nextDouble() * 40 - 20, cy = rnd.nextDouble() * 40 - 20, cz = -rnd.nextDouble() * 40 - 5;
            if (i % 3 == 0) {
                s.append(String.format("vv %.4f %.4f %.4f %.4f 0 0%nss %d%n", cx, cy, cz, 0.2 + rnd.nextDouble(), v++));
            } else {
                for (int k = 0; k < 3; k++) {
                    s.append(String.format("vv %.4f %.4f %.4f 0 0 1%n", cx + rnd.nextDouble() * 3, cy + rnd.nextDouble() * 3,
                            cz + rnd.nextDouble() * 3));
                }
                s.append(String.format("ts %d %d %d%n", v, v + 1, v + 2));
                v += 3;
            }
        }
        SceneGeometry g = geometry(s.toString());
        Bvh bvh = Bvh.build(g);
        assertThat(bvh.nodeCount()).isGreaterThan(1);
        Intersector fast = new Intersector(g, bvh), slow = new Intersector(g, null);
        Hit a = new Hit(), b = new Hit();
        int hits = 0;
        for (int i = 0; i < 20000; i++) {
            double dx = rnd.nextDouble() - 0.5, dy = rnd.nextDouble() - 0.5, dz = -1;
            boolean fa = fast.nearest(0, 0, 10, dx, dy, dz, 0, INF, a);
            boolean sb = slow.nearest(0, 0, 10, dx, dy, dz, 0, INF, b);
            assertThat(fa).isEqualTo(sb);
            if (fa) {
                hits++;
                assertThat(a.t).isEqualTo(b.t);
                assertThat(a.kind * 100000 + a.index).isEqualTo(b.kind * 100000 + b.index);
            }
            assertThat(fast.occluded(0, 0, 10, dx, dy, dz, 0, 40)).isEqualTo(slow.occluded(0, 0, 10, dx, dy, dz, 0, 40));
        }
        assertThat(hits).isGreaterThan(1000);
    }
}
