package rt.accel;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import rt.math.Affine;
import rt.math.Vec3;
import rt.scene.Group;
import rt.scene.Instance;
import rt.scene.Material;
import rt.scene.Plane;
import rt.scene.Scene;
import rt.scene.Sphere;
import rt.scene.Surface;
import rt.scene.Triangles;
import rt.scene.Vertices;

/**
 * The scene's surfaces ready for intersection (RTS-SPEC §4), in flat arrays:
 *
 * <ul>
 *   <li>Spheres, one per placed copy: the affine map from world space to the unit sphere's
 *       space (12 doubles), so a sphere under any non-singular CMT is intersected as the
 *       exact ellipsoid.
 *   <li>Planes, one per placed copy: a world point and the unit world normal (6).
 *   <li>Triangles are shared, not copied: the triangles of one model (one {@link Group})
 *       that share one CMT S (one {@link Triangles}) form a {@link Mesh} in the space of their
 *       raw vertex coordinates, on the scene model's own arrays, stored once however often
 *       the model is placed. Each placement is an
 *       <em>instance</em>: the mesh and its transform to world space (the instancing CMTs
 *       times S) with the inverse, into which rays are taken. A model placed 1000 times
 *       costs one mesh and 1000 transforms.
 *   <li>Materials: k_a, k_d, k_s (3 each) and p, 10 doubles per material: first the scene's
 *       triangle materials in their order (so a mesh uses the scene's material indices
 *       as they are), then those of spheres and planes.
 * </ul>
 *
 * <p><b>Levels.</b> A scene that places few copies (at most {@link #FLATTEN_ALL}, counting
 * every instance's) is one level, the world, as above. In a bigger one, models instanced
 * inside models ({@code io} in a definition) are not copied out: a model placing more than
 * {@link #FLATTEN_SMALL} copies becomes a <em>level</em> of its own, a {@code SceneGeometry}
 * in the model's space with its spheres, mesh instances and <em>child instances</em> (a
 * nested level and the transform from its space to this one), made once however often it
 * is placed, as Embree's and OptiX's multi-level instancing keep instances of instances.
 * Memory and build time then grow with the models and {@code io} lines, not with the
 * copies: 24 models each placing ten of the one before are 24 small levels, not 10²⁴
 * spheres. Smaller models are copied into the level that places them, as the world's
 * always were. Planes, which no box bounds, are always copied into the world.
 *
 * <p>Models that place nothing, and hidden models never instanced, are never visited. The
 * arrays are public or package-private for the hot loops that read them; nothing may write
 * to them.
 */
public final class SceneGeometry {
    public static final int MATERIAL_STRIDE = 10;
    /**
     * A scene placing at most this many copies of spheres, planes and meshes is flattened
     * into the world level, as every scene was before levels existed: its pictures are those
     * of the flattening, bit for bit.
     */
    public static final long FLATTEN_ALL = 1 << 16;
    /** In a bigger scene, a model placing at most this many copies is copied into the level that places it. */
    public static final long FLATTEN_SMALL = 64;

    public final double[] sphereToUnit;
    /**
     * Per sphere: world centre and r² when the sphere is round in world space (its CMT a
     * similarity), else r² = 0; lets the intersector reject misses without a transform.
     */
    final double[] sphereBall;
    public final int[] sphereMaterial;
    final int sphereCount;

    public final double[] planes;
    public final int[] planeMaterial;
    final int planeCount;

    /** The material table (the world's; null in a nested level, whose indices are the world's). */
    public final double[] materials;

    /** Every mesh of the scene (the same array in every level). */
    final Mesh[] meshes;
    final int instanceCount;
    final int[] instanceMesh;
    /** Per instance: mesh → this level (12) and this level → mesh (12); identity instances skip the ray transform. */
    final double[] instanceToWorld, worldToInstance;
    final boolean[] instanceIdentity;

    /** Per child instance: the nested level it places. */
    final SceneGeometry[] childLevel;
    final int childCount;
    /** Per child instance: its level's space → this level's space (12) and the inverse (12). */
    final double[] childToParent, parentToChild;
    final boolean[] childIdentity;
    /**
     * Per child instance: a ball holding it, in this level's space (centre x y z, r²). A ray
     * is taken into the child only if it passes through the ball: a ball's outline is a
     * disc, a box's up to √3 times wider, and the rays a level does not stop, which pass
     * between copies, multiply level after level by what the bounds let through.
     */
    final double[] childBall;
    /** 0 for the world; nested levels are numbered from 1 (the index of their tree in {@link Bvh}). */
    final int levelId;
    /** The world's: every level by {@link #levelId}, the world at 0; null in a nested level. */
    final SceneGeometry[] levels;
    /** How many nested levels a ray can enter below this one, one inside the other (0: none). */
    final int levelHeight;
    /** A nested level's: the box of its bounded primitives in its own space (min x y z, max x y z). */
    final double[] levelBox;
    /**
     * A nested level's: a ball holding its bounded primitives, in its own space (centre x y z,
     * radius). A box turned and boxed again grows by up to √3 on each axis, level after level;
     * a ball turned stays the same ball, so a child instance's bounds are its level's box
     * image cut down to the box of its ball's image.
     */
    final double[] levelBall;

    /** Copies placed by this level and every level below it, counting every instance (saturating at Long.MAX_VALUE). */
    private final long placedSpheres, placedTriangles, placedMeshInstances, placedChildren;
    /** Where each primitive came from, or null (the renderer's geometry records none). */
    private final Provenance provenance;
    /** Time this took to make, the meshes' BVHs included. */
    final long buildNanos;

    private SceneGeometry(Builder b, Mesh[] meshes, double[] materials, SceneGeometry[] levels, long nanos) {
        buildNanos = nanos;
        sphereToUnit = Arrays.copyOf(b.sph, b.nSph * 12);
        sphereBall = new double[4 * b.nSph];
        for (int i = 0; i < b.nSph; i++) ball(i);
        sphereMaterial = Arrays.copyOf(b.sphMat, b.nSph);
        sphereCount = b.nSph;
        planes = Arrays.copyOf(b.pln, b.nPln * 6);
        planeMaterial = Arrays.copyOf(b.plnMat, b.nPln);
        planeCount = b.nPln;
        this.materials = materials;
        this.meshes = meshes;
        instanceCount = b.instances.count();
        instanceMesh = b.instances.targets();
        instanceToWorld = b.instances.toLevel();
        worldToInstance = b.instances.fromLevel();
        instanceIdentity = b.instances.identities();
        childCount = b.children.count();
        childLevel = new SceneGeometry[childCount];
        for (int k = 0; k < childCount; k++) childLevel[k] = levels[b.children.target(k)]; // made before this (post-order)
        childToParent = b.children.toLevel();
        parentToChild = b.children.fromLevel();
        childIdentity = b.children.identities();
        levelId = b.id;
        this.levels = levelId == 0 ? levels : null;
        if (levelId == 0) levels[0] = this;
        long t = 0;
        for (int i = 0; i < instanceCount; i++) t += meshes[instanceMesh[i]].count;
        long spheres = sphereCount, instances = instanceCount, children = childCount;
        int height = 0;
        for (SceneGeometry c : childLevel) {
            spheres = saturated(spheres, c.placedSpheres);
            t = saturated(t, c.placedTriangles);
            instances = saturated(instances, c.placedMeshInstances);
            children = saturated(children, c.placedChildren);
            height = Math.max(height, c.levelHeight + 1);
        }
        placedSpheres = spheres;
        placedTriangles = t;
        placedMeshInstances = instances;
        placedChildren = children;
        levelHeight = height;
        levelBox = levelId == 0 ? null : box();
        levelBall = levelId == 0 ? null : ball();

        childBall = new double[4 * childCount];
        double[] ball = new double[4];
        for (int c = 0; c < childCount; c++) {
            double[] lb = childLevel[c].levelBall;
            ballImage(lb[0], lb[1], lb[2], lb[3], childToParent, 12 * c, ball);
            childBall[4 * c] = ball[0];
            childBall[4 * c + 1] = ball[1];
            childBall[4 * c + 2] = ball[2];
            childBall[4 * c + 3] = ball[3] * ball[3];
        }
        provenance = b.provenance;
        if (provenance != null) provenance.geometry = this;
    }

    /** a + b for counts ≥ 0, held at Long.MAX_VALUE rather than wrapping (10 copies nested 24 deep are 10²⁴). */
    static long saturated(long a, long b) {
        long s = a + b;
        return s < 0 ? Long.MAX_VALUE : s;
    }

    /** The union of the bounded primitives' boxes, in this level's space. */
    private double[] box() {
        double[] box = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
            Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        float[] b = new float[6];
        for (int i = 0, n = boundedCount(); i < n; i++) {
            bounds(i, b, 0);
            for (int k = 0; k < 3; k++) {
                box[k] = Math.min(box[k], b[k]);
                box[3 + k] = Math.max(box[3 + k], b[3 + k]);
            }
        }
        return box;
    }

    /**
     * A small ball holding every bounded primitive's ball: from the centre of
     * {@link #levelBox}, the centre walks towards the farthest ball by a shrinking step
     * (Bădoiu and Clarkson 2003, an approximation of the smallest enclosing ball), and the
     * radius is then what covers all from the best centre found.
     */
    private double[] ball() {
        int n = boundedCount();
        double[] balls = new double[4 * n], b = new double[4];
        for (int i = 0; i < n; i++) {
            primitiveBall(i, b);
            System.arraycopy(b, 0, balls, 4 * i, 4);
        }
        double cx = 0.5 * (levelBox[0] + levelBox[3]), cy = 0.5 * (levelBox[1] + levelBox[4]), cz = 0.5 * (levelBox[2] + levelBox[5]);
        double bestR = Double.POSITIVE_INFINITY, bx = cx, by = cy, bz = cz;
        for (int step = 1; step <= 64; step++) {
            double r = 0;
            int far = 0;
            for (int i = 0; i < n; i++) {
                double d = Math.sqrt(sq(balls[4 * i] - cx) + sq(balls[4 * i + 1] - cy) + sq(balls[4 * i + 2] - cz)) + balls[4 * i + 3];
                if (d > r) {
                    r = d;
                    far = i;
                }
            }
            if (r < bestR) {
                bestR = r;
                bx = cx;
                by = cy;
                bz = cz;
            }
            // towards the far ball's far side: the point of it farthest from the centre
            double fx = balls[4 * far] - cx, fy = balls[4 * far + 1] - cy, fz = balls[4 * far + 2] - cz;
            double len = Math.sqrt(fx * fx + fy * fy + fz * fz);
            double reach = len == 0 ? 0 : (len + balls[4 * far + 3]) / len;
            double w = 1.0 / (step + 1);
            cx += w * fx * reach;
            cy += w * fy * reach;
            cz += w * fz * reach;
        }
        return new double[] {bx, by, bz, bestR * (1 + 1e-9)};
    }

    /** A ball holding primitive id of this level, in this level's space (centre, radius) into b[0..3]. */
    private void primitiveBall(int id, double[] b) {
        if (id < sphereCount) {
            // unit sphere → level: centre the translation, radius at most the linear part's norm
            double[] u = Affine.of(Arrays.copyOfRange(sphereToUnit, 12 * id, 12 * id + 12)).inverse().toArray();
            ballImage(0, 0, 0, 1, u, 0, b);
            return;
        }
        int inst = id - sphereCount;
        if (inst < instanceCount) {
            Mesh mesh = meshes[instanceMesh[inst]];
            ballImage(mesh.ball[0], mesh.ball[1], mesh.ball[2], mesh.ball[3], instanceToWorld, 12 * inst, b);
        } else {
            int c = inst - instanceCount;
            double[] lb = childLevel[c].levelBall;
            ballImage(lb[0], lb[1], lb[2], lb[3], childToParent, 12 * c, b);
        }
    }

    /**
     * A ball holding the image of ball (x, y, z; r) under the affine map m[o..o+11]: the
     * centre's image and r times a bound on the map's largest stretch: its scale where the
     * map is a similarity (LᵀL = s²I, as {@link #ball(int)} tests), else the Frobenius norm.
     */
    private static void ballImage(double x, double y, double z, double r, double[] m, int o, double[] b) {
        b[0] = m[o] * x + m[o + 1] * y + m[o + 2] * z + m[o + 3];
        b[1] = m[o + 4] * x + m[o + 5] * y + m[o + 6] * z + m[o + 7];
        b[2] = m[o + 8] * x + m[o + 9] * y + m[o + 10] * z + m[o + 11];
        b[3] = r * stretch(m, o) + 1e-9 * (Math.abs(b[0]) + Math.abs(b[1]) + Math.abs(b[2]));
    }

    /** A bound on how far the linear part of m[o..o+11] stretches a vector, with a margin for rounding. */
    private static double stretch(double[] m, int o) {
        double f2 = 0;
        for (int i = 0; i < 3; i++) for (int j = 0; j < 3; j++) f2 += sq(m[o + 4 * i + j]);
        double s2 = f2 / 3;
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                // column dot products: LᵀL
                double dot = m[o + i] * m[o + j] + m[o + 4 + i] * m[o + 4 + j] + m[o + 8 + i] * m[o + 8 + j];
                if (!(Math.abs(dot - (i == j ? s2 : 0)) <= 1e-12 * s2)) return Math.sqrt(f2) * (1 + 1e-12);
            }
        }
        return Math.sqrt(s2) * (1 + 1e-9);
    }

    public static SceneGeometry of(Scene scene) { return of(scene, Intersector.BVH_THRESHOLD); }

    /** With a BVH for every mesh of at least {@code treeAt} triangles (tests and benchmarks choose). */
    public static SceneGeometry of(Scene scene, int treeAt) { return build(scene, treeAt, FLATTEN_ALL, FLATTEN_SMALL, false); }

    /**
     * With levels made where a scene places more than {@code flattenAll} copies, for every
     * model placing more than {@code flattenSmall} (tests: 0 and 0 make a level of every
     * instanced model that places anything; {@code Long.MAX_VALUE} flattens everything).
     */
    public static SceneGeometry of(Scene scene, long flattenAll, long flattenSmall) {
        return build(scene, Intersector.BVH_THRESHOLD, flattenAll, flattenSmall, false);
    }

    /** The same geometry, also recording where each primitive came from (for explaining pixels). */
    public static SceneGeometry withProvenance(Scene scene) { return withProvenance(scene, FLATTEN_ALL, FLATTEN_SMALL); }

    /** {@link #withProvenance(Scene)} with the levels chosen as {@link #of(Scene, long, long)} does. */
    public static SceneGeometry withProvenance(Scene scene, long flattenAll, long flattenSmall) {
        return build(scene, Intersector.BVH_THRESHOLD, flattenAll, flattenSmall, true);
    }

    private static SceneGeometry build(Scene scene, int treeAt, long flattenAll, long flattenSmall, boolean provenance) {
        long start = System.nanoTime();
        Shared s = new Shared(scene.vertices(), treeAt, flattenSmall, provenance ? scene.materials() : null);
        for (Material m : scene.materials()) s.appendMaterial(m);
        Counts all = s.counts(scene.root());
        s.flattenEverything = saturated(all.bounded(), all.planes()) <= flattenAll;
        Builder world = new Builder(s, 0);
        world.add(scene.root(), Affine.IDENTITY);
        Mesh[] meshes = s.meshList.toArray(new Mesh[0]);
        SceneGeometry[] levels = new SceneGeometry[s.levels.size() + 1];
        for (Builder b : s.levels) levels[b.id] = new SceneGeometry(b, meshes, null, levels, 0); // children first
        double[] materials = Arrays.copyOf(s.mat, s.nMat * MATERIAL_STRIDE);
        return new SceneGeometry(world, meshes, materials, levels, System.nanoTime() - start);
    }

    /** Where each primitive came from; null unless built {@link #withProvenance}. */
    public Provenance provenance() { return provenance; }

    /** Fills sphereBall for sphere i: round when the world→unit linear part L has L·Lᵀ = s²·I (to 1e-12). */
    private void ball(int i) {
        double[] a = sphereToUnit;
        int o = 12 * i;
        double s2 = (sq(a[o]) + sq(a[o + 1]) + sq(a[o + 2]) + sq(a[o + 4]) + sq(a[o + 5]) + sq(a[o + 6])
                + sq(a[o + 8]) + sq(a[o + 9]) + sq(a[o + 10])) / 3;
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                double dot = a[o + 4 * r] * a[o + 4 * c] + a[o + 4 * r + 1] * a[o + 4 * c + 1] + a[o + 4 * r + 2] * a[o + 4 * c + 2];
                if (!(Math.abs(dot - (r == c ? s2 : 0)) <= 1e-12 * s2)) return; // not round: r² stays 0
            }
        }
        Affine u = Affine.of(Arrays.copyOfRange(a, o, o + 12)).inverse();
        sphereBall[4 * i] = u.get(0, 3);
        sphereBall[4 * i + 1] = u.get(1, 3);
        sphereBall[4 * i + 2] = u.get(2, 3);
        sphereBall[4 * i + 3] = 1 / s2;
    }

    /** Spheres in this level itself (the world's: every sphere copied into it). */
    public int sphereCount() { return sphereCount; }
    /** Spheres placed in the scene, counting every instance's copies in every level (saturating at Long.MAX_VALUE). */
    public long placedSphereCount() { return placedSpheres; }
    /** Triangles placed in the scene, counting every instance's copies (saturating at Long.MAX_VALUE). */
    public long placedTriangleCount() { return placedTriangles; }
    /** Triangles placed in the scene (as {@link #placedTriangleCount()}), for scenes below 2³¹. */
    public int triangleCount() { return (int) Math.min(Integer.MAX_VALUE, placedTriangles); }
    /** Mesh instances placed, counting those in every copy of every level. */
    public long placedMeshInstanceCount() { return placedMeshInstances; }
    /** Nested levels: distinct models kept as levels of their own (0 for a flattened scene). */
    public int levelCount() { return levels == null ? 0 : levels.length - 1; }
    /** Child instances (a level placed in another) counting every copy, from this level down. */
    public long placedLevelInstanceCount() { return placedChildren; }
    /** How deep levels nest below this one. */
    public int levelHeight() { return levelHeight; }
    /** Triangles stored: each mesh once, however often it is placed. */
    public long storedTriangleCount() {
        long n = 0;
        for (Mesh m : meshes) n += m.count;
        return n;
    }
    public int planeCount() { return planeCount; }
    /** Time making this took, its meshes' BVHs included. */
    public long meshBuildNanos() { return buildNanos; }
    public int meshCount() { return meshes.length; }
    /** Mesh instances in this level itself. */
    public int instanceCount() { return instanceCount; }
    /** Child instances (nested levels placed) in this level itself. */
    public int childCount() { return childCount; }
    /** This level's primitives an acceleration structure can bound: spheres, then mesh instances, then child instances. */
    public int boundedCount() { return sphereCount + instanceCount + childCount; }

    /**
     * Writes the bounds of this level's primitive {@code id} (spheres first, then mesh
     * instances, then child instances) in this level's space into out[at..at+5], rounded
     * outwards to floats.
     */
    void bounds(int id, float[] out, int at) {
        if (id < sphereCount) {
            // unit→world U = (world→unit)⁻¹; the ellipsoid's half extent on axis i is ‖row i of U's linear part‖
            Affine u = Affine.of(Arrays.copyOfRange(sphereToUnit, 12 * id, 12 * id + 12)).inverse();
            for (int i = 0; i < 3; i++) {
                double e = Math.sqrt(sq(u.get(i, 0)) + sq(u.get(i, 1)) + sq(u.get(i, 2)));
                e *= 1 + 1e-12; // cover rounding in the inverse
                BvhTree.putBounds(out, at + i, u.get(i, 3) - e, u.get(i, 3) + e);
            }
            return;
        }
        int inst = id - sphereCount;
        if (inst < instanceCount) boxImage(meshes[instanceMesh[inst]].box, instanceToWorld, 12 * inst, out, at);
        else childBounds(inst - instanceCount, out, at);
    }

    /** Child instance c's bounds: its level's box image, cut down to the box of its level's ball image. */
    private void childBounds(int c, float[] out, int at) {
        boxImage(childLevel[c].levelBox, childToParent, 12 * c, out, at);
        double[] lb = childLevel[c].levelBall, b = new double[4];
        ballImage(lb[0], lb[1], lb[2], lb[3], childToParent, 12 * c, b);
        for (int i = 0; i < 3; i++) {
            float lo = Math.max(out[at + i], Math.nextDown((float) (b[i] - b[3]))), hi = Math.min(out[at + 3 + i], Math.nextUp((float) (b[i] + b[3])));
            if (lo <= hi) {
                out[at + i] = lo;
                out[at + 3 + i] = hi;
            }
        }
    }

    /** The bounds of box mb (min x y z, max x y z) under the affine map m[o..o+11], rounded outwards, into out[at..at+5]. */
    private static void boxImage(double[] mb, double[] m, int o, float[] out, int at) {
        for (int i = 0; i < 3; i++) {
            // the image of an axis-aligned box: centre ± Σ_j |m_ij|·half_j (Arvo 1990)
            double c = m[o + 4 * i + 3], e = 0;
            for (int j = 0; j < 3; j++) {
                double mij = m[o + 4 * i + j];
                c += mij * 0.5 * (mb[j] + mb[3 + j]);
                e += Math.abs(mij) * 0.5 * (mb[3 + j] - mb[j]);
            }
            double pad = 1e-9 * (Math.abs(c) + e); // rounding of the transform
            BvhTree.putBounds(out, at + i, c - e - pad, c + e + pad);
        }
    }

    /**
     * The world-space normals of triangle {@code tri} of instance {@code inst}, computed as
     * RTS-SPEC §2/§4 state: out[0..2] the unit geometric normal (p_b − p_a) × (p_c − p_a) of
     * the world corners, turned to the side the corner normals point to; out[3..11] the unit
     * world corner normals, normalise(inverse transpose · d/‖d‖), or all zero when the
     * triangle is flat (some corner's d is zero).
     */
    public void triangleNormals(int inst, int tri, double[] out) {
        normals(meshes[instanceMesh[inst]], tri, instanceToWorld, worldToInstance, 12 * inst, out);
    }

    /** {@link #triangleNormals(int, int, double[])} of the triangle a hit names, in whatever level it lies. */
    public void triangleNormals(Hit h, double[] out) {
        if (h.depth == 0) triangleNormals(h.instance, h.index, out);
        else normals(h.level.meshes[h.level.instanceMesh[h.instance]], h.index, h.meshToWorld, h.worldToMesh, 0, out);
    }

    /** The normals of triangle tri of a mesh placed with mesh → world m[o..o+11] and world → mesh w[o..o+11]. */
    private static void normals(Mesh mesh, int tri, double[] m, double[] w, int o, double[] out) {
        double[] v = mesh.positions;
        int a = mesh.corners[3 * tri], b = mesh.corners[3 * tri + 1], c = mesh.corners[3 * tri + 2];
        // world corners, as Affine.applyToPoint computes them
        double ax = m[o] * v[a] + m[o + 1] * v[a + 1] + m[o + 2] * v[a + 2] + m[o + 3];
        double ay = m[o + 4] * v[a] + m[o + 5] * v[a + 1] + m[o + 6] * v[a + 2] + m[o + 7];
        double az = m[o + 8] * v[a] + m[o + 9] * v[a + 1] + m[o + 10] * v[a + 2] + m[o + 11];
        double bx = m[o] * v[b] + m[o + 1] * v[b + 1] + m[o + 2] * v[b + 2] + m[o + 3] - ax;
        double by = m[o + 4] * v[b] + m[o + 5] * v[b + 1] + m[o + 6] * v[b + 2] + m[o + 7] - ay;
        double bz = m[o + 8] * v[b] + m[o + 9] * v[b + 1] + m[o + 10] * v[b + 2] + m[o + 11] - az;
        double cx = m[o] * v[c] + m[o + 1] * v[c + 1] + m[o + 2] * v[c + 2] + m[o + 3] - ax;
        double cy = m[o + 4] * v[c] + m[o + 5] * v[c + 1] + m[o + 6] * v[c + 2] + m[o + 7] - ay;
        double cz = m[o + 8] * v[c] + m[o + 9] * v[c + 1] + m[o + 10] * v[c + 2] + m[o + 11] - az;
        unit(by * cz - bz * cy, bz * cx - bx * cz, bx * cy - by * cx, out, 0);
        // the corner normals (the vertices' directions), read where the scene keeps them
        double[] n = out;
        mesh.normal(a, n, 3);
        mesh.normal(b, n, 6);
        mesh.normal(c, n, 9);
        boolean curved = !zero(n, 3) && !zero(n, 6) && !zero(n, 9);
        if (!curved) {
            Arrays.fill(out, 3, 12, 0);
        } else {
            worldNormal(n, 3, w, o, out, 3);
            worldNormal(n, 6, w, o, out, 6);
            worldNormal(n, 9, w, o, out, 9);
            double sx = out[3] + out[6] + out[9], sy = out[4] + out[7] + out[10], sz = out[5] + out[8] + out[11];
            if (out[0] * sx + out[1] * sy + out[2] * sz < 0) {
                out[0] = -out[0];
                out[1] = -out[1];
                out[2] = -out[2];
            }
        }
    }

    /**
     * The world corners a, b, c of triangle {@code tri} of instance {@code inst} into
     * out[at..at+8], as {@link #triangleNormals} computes them (Affine.applyToPoint's order).
     */
    public void triangleCorners(int inst, int tri, double[] out, int at) {
        corners(meshes[instanceMesh[inst]], tri, instanceToWorld, 12 * inst, out, at);
    }

    /** {@link #triangleCorners(int, int, double[], int)} of the triangle a hit names, in whatever level it lies. */
    public void triangleCorners(Hit h, double[] out, int at) {
        if (h.depth == 0) triangleCorners(h.instance, h.index, out, at);
        else corners(h.level.meshes[h.level.instanceMesh[h.instance]], h.index, h.meshToWorld, 0, out, at);
    }

    private static void corners(Mesh mesh, int tri, double[] m, int o, double[] out, int at) {
        double[] v = mesh.positions;
        for (int k = 0; k < 3; k++, at += 3) {
            int p = mesh.corners[3 * tri + k];
            out[at] = m[o] * v[p] + m[o + 1] * v[p + 1] + m[o + 2] * v[p + 2] + m[o + 3];
            out[at + 1] = m[o + 4] * v[p] + m[o + 5] * v[p + 1] + m[o + 6] * v[p + 2] + m[o + 7];
            out[at + 2] = m[o + 8] * v[p] + m[o + 9] * v[p + 1] + m[o + 10] * v[p + 2] + m[o + 11];
        }
    }

    private static boolean zero(double[] n, int at) { return n[at] == 0 && n[at + 1] == 0 && n[at + 2] == 0; }

    /** normalise(Lᵀ · normalise(d)) with L the linear part of world→mesh: the inverse transpose of mesh→world. */
    private static void worldNormal(double[] n, int at, double[] w, int o, double[] out, int to) {
        unit(n[at], n[at + 1], n[at + 2], out, to);
        double dx = out[to], dy = out[to + 1], dz = out[to + 2];
        unit(w[o] * dx + w[o + 4] * dy + w[o + 8] * dz, w[o + 1] * dx + w[o + 5] * dy + w[o + 9] * dz,
                w[o + 2] * dx + w[o + 6] * dy + w[o + 10] * dz, out, to);
    }

    /**
     * (x, y, z) scaled to unit length into out[at..at+2]; the zero vector stays zero.
     * Components whose squares under- or overflow (1e-200, 1e200) are first divided by the
     * largest, as {@link Vec3#normalized} does, so such a direction is still a direction.
     */
    private static void unit(double x, double y, double z, double[] out, int at) {
        double len = Math.sqrt(x * x + y * y + z * z);
        if (!(len > 0x1p-500 && len < 0x1p500)) {
            double s = Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z)));
            if (s > 0 && Double.isFinite(s)) {
                x /= s;
                y /= s;
                z /= s;
                len = Math.sqrt(x * x + y * y + z * z);
            }
        }
        double inv = len == 0 ? 0 : 1 / len;
        out[at] = x * inv;
        out[at + 1] = y * inv;
        out[at + 2] = z * inv;
    }

    /** The material index of triangle {@code tri} of instance {@code inst}. */
    public int triangleMaterial(int inst, int tri) {
        Mesh mesh = meshes[instanceMesh[inst]];
        return mesh.source.material(mesh.original(tri));
    }

    /** The input line of triangle {@code tri} of instance {@code inst} (a hit's {@link Hit#index}). */
    public int triangleLine(int inst, int tri) {
        Mesh mesh = meshes[instanceMesh[inst]];
        return mesh.source.line(mesh.original(tri));
    }

    /** The material index of the sphere or triangle a hit names, in whatever level it lies. */
    public int material(Hit h) {
        SceneGeometry g = h.depth == 0 ? this : h.level;
        return h.kind == Hit.SPHERE ? g.sphereMaterial[h.index] : h.kind == Hit.PLANE ? planeMaterial[h.index]
                : g.triangleMaterial(h.instance, h.index);
    }

    /**
     * Completes a hit found in a nested level (on the world: {@code h.depth > 0}): composes
     * the transforms of the child instances on its path into world → unit sphere
     * ({@link Hit#sphereToUnit}) or mesh ↔ world ({@link Hit#meshToWorld}, {@link Hit#worldToMesh}).
     */
    void completeNested(Hit h) {
        double[] toWorld = h.scratch, fromWorld = h.scratch2;
        System.arraycopy(IDENTITY, 0, toWorld, 0, 12);
        System.arraycopy(IDENTITY, 0, fromWorld, 0, 12);
        SceneGeometry g = this;
        for (int k = 0; k < h.depth; k++) {
            int c = h.path[k];
            compose(toWorld, 0, g.childToParent, 12 * c, toWorld);     // C ← C · (child → parent)
            compose(g.parentToChild, 12 * c, fromWorld, 0, fromWorld); // W ← (parent → child) · W
            g = g.childLevel[c];
        }
        if (h.kind == Hit.SPHERE) {
            compose(g.sphereToUnit, 12 * h.index, fromWorld, 0, h.sphereToUnit);
        } else {
            compose(toWorld, 0, g.instanceToWorld, 12 * h.instance, h.meshToWorld);
            compose(g.worldToInstance, 12 * h.instance, fromWorld, 0, h.worldToMesh);
        }
    }

    private static final double[] IDENTITY = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};

    /** out[0..11] = a[ao..ao+11] · b[bo..bo+11] as affine maps (b applied first); out may be a or b. */
    private static void compose(double[] a, int ao, double[] b, int bo, double[] out) {
        double r0 = 0, r1 = 0, r2 = 0, r3 = 0, r4 = 0, r5 = 0, r6 = 0, r7 = 0, r8 = 0, r9 = 0, r10 = 0, r11 = 0;
        for (int k = 0; k < 3; k++) {
            double a0 = a[ao + k], a1 = a[ao + 4 + k], a2 = a[ao + 8 + k]; // column k of a's linear part
            double b0 = b[bo + 4 * k], b1 = b[bo + 4 * k + 1], b2 = b[bo + 4 * k + 2], b3 = b[bo + 4 * k + 3]; // row k of b
            r0 += a0 * b0; r1 += a0 * b1; r2 += a0 * b2; r3 += a0 * b3;
            r4 += a1 * b0; r5 += a1 * b1; r6 += a1 * b2; r7 += a1 * b3;
            r8 += a2 * b0; r9 += a2 * b1; r10 += a2 * b2; r11 += a2 * b3;
        }
        r3 += a[ao + 3];
        r7 += a[ao + 7];
        r11 += a[ao + 11];
        out[0] = r0; out[1] = r1; out[2] = r2; out[3] = r3; out[4] = r4; out[5] = r5;
        out[6] = r6; out[7] = r7; out[8] = r8; out[9] = r9; out[10] = r10; out[11] = r11;
    }

    /**
     * The world corners of every placed triangle, 9 doubles each, instance by instance and
     * in input order within each: a fresh array for tests and tools (the renderer never makes one).
     */
    public double[] worldTriangleCorners() {
        double[] out = new double[9 * triangleCount()];
        corners(Affine.IDENTITY, out, 0);
        return out;
    }

    /** Writes this level's triangles under level → world {@code toWorld} from out[k], then its children's; returns the new k. */
    private int corners(Affine toWorld, double[] out, int k) {
        for (int inst = 0; inst < instanceCount; inst++) {
            Mesh mesh = meshes[instanceMesh[inst]];
            Affine local = Affine.of(Arrays.copyOfRange(instanceToWorld, 12 * inst, 12 * inst + 12));
            Affine m = toWorld == Affine.IDENTITY ? local : toWorld.times(local);
            for (int t = 0; t < mesh.count; t++) {
                for (int c = 0; c < 3; c++) {
                    Vec3 p = m.applyToPoint(mesh.vertices.position(mesh.source.corner(t, c)));
                    out[k++] = p.x();
                    out[k++] = p.y();
                    out[k++] = p.z();
                }
            }
        }
        for (int c = 0; c < childCount; c++) {
            k = childLevel[c].corners(toWorld.times(Affine.of(Arrays.copyOfRange(childToParent, 12 * c, 12 * c + 12))), out, k);
        }
        return k;
    }

    private static double sq(double v) { return v * v; }

    /** Copies a model places, counting every instance's, held at Long.MAX_VALUE: bounded ones (spheres, meshes) and planes. */
    private record Counts(long bounded, long planes) {}

    /** What the builders of all levels share: the material table, the meshes, the levels made so far. */
    private static final class Shared {
        final Vertices v;
        /** Meshes of at least this many triangles get a BVH. */
        final int treeAt;
        final long flattenSmall;
        /** True: the whole scene is copied into the world, as before levels. */
        boolean flattenEverything;
        /** The scene's materials where provenance is recorded, else null. */
        final List<Material> provenanceMaterials;
        double[] mat = new double[MATERIAL_STRIDE * 4];
        int nMat;
        final Map<Material, Integer> materialIndex = new IdentityHashMap<>();
        final List<Mesh> meshList = new ArrayList<>();
        /** Per model: its meshes, one per distinct surface CMT, built when the model is first placed. */
        final Map<Group, Map<Affine, Integer>> meshesOf = new IdentityHashMap<>();
        /** Scene vertex → mesh vertex while a mesh is made (see {@link Mesh}). */
        int[] vertexScratch;
        final Map<Group, Counts> counts = new IdentityHashMap<>();
        /** Per model made a level: its id, or −1 where the level came out empty. */
        final Map<Group, Integer> levelOf = new IdentityHashMap<>();
        /** The nested levels' builders, id − 1 each, children before the levels that place them. */
        final List<Builder> levels = new ArrayList<>();

        Shared(Vertices v, int treeAt, long flattenSmall, List<Material> provenanceMaterials) {
            this.v = v;
            this.treeAt = treeAt;
            this.flattenSmall = flattenSmall;
            this.provenanceMaterials = provenanceMaterials;
        }

        /** What g places, each model counted once however often it is instanced: bounded by the input's size. */
        Counts counts(Group g) {
            Counts known = counts.get(g);
            if (known != null) return known;
            long bounded = g.triangles().size(), planes = 0;
            for (Surface s : g.surfaces()) {
                if (s instanceof Plane) planes++;
                else bounded++;
            }
            for (Instance i : g.instances()) {
                Counts c = counts(i.model());
                bounded = saturated(bounded, c.bounded());
                if (i.planes()) planes = saturated(planes, c.planes());
            }
            Counts c = new Counts(bounded, planes);
            counts.put(g, c);
            return c;
        }

        /** The id of model g's level, made on first use (−1: nothing in it can be bounded). */
        int level(Group g) {
            Integer known = levelOf.get(g);
            if (known != null) return known;
            Builder b = new Builder(this, levels.size() + 1);
            b.add(g, Affine.IDENTITY);
            int id = -1;
            if (b.nSph + b.instances.count() + b.children.count() > 0) {
                b.id = id = levels.size() + 1; // numbered once its children are, so children come first
                levels.add(b);
            }
            levelOf.put(g, id);
            return id;
        }

        /** The meshes of model g, one per {@link Triangles} (per CMT), built when g is first placed. */
        Map<Affine, Integer> meshes(Group g) {
            Map<Affine, Integer> known = meshesOf.get(g);
            if (known != null) return known;
            Map<Affine, Integer> result = new java.util.LinkedHashMap<>();
            for (Triangles t : g.triangles()) {
                result.put(t.transform(), meshList.size());
                if (vertexScratch == null) {
                    vertexScratch = new int[v.count()];
                    Arrays.fill(vertexScratch, -1);
                }
                meshList.add(new Mesh(v, t, treeAt, vertexScratch));
            }
            meshesOf.put(g, result);
            return result;
        }

        int material(Material m) {
            Integer known = materialIndex.get(m);
            return known != null ? known : appendMaterial(m);
        }

        /** Adds m as the next material, whether or not it is already there (the scene's materials keep their indices). */
        int appendMaterial(Material m) {
            if (mat.length < (nMat + 1) * MATERIAL_STRIDE) mat = Arrays.copyOf(mat, mat.length * 2);
            int o = nMat * MATERIAL_STRIDE;
            Builder.put(mat, o, m.ambient());
            Builder.put(mat, o + 3, m.diffuse());
            Builder.put(mat, o + 6, m.specular());
            mat[o + 9] = m.exponent();
            materialIndex.putIfAbsent(m, nMat);
            return nMat++;
        }
    }

    /** The arrays of one level while it is made: the world (id 0) or a nested level. */
    private static final class Builder {
        final Shared s;
        final Vertices v;
        /** 0: the world, which alone holds planes; a nested level's planes are copied into the world. */
        int id;
        final boolean world;
        double[] sph = new double[12 * 4], pln = new double[6 * 2];
        int[] sphMat = new int[4], plnMat = new int[2];
        int nSph, nPln;
        final Placements instances = new Placements(), children = new Placements();
        final Provenance provenance;
        /** With provenance: the instances that place the group being added, innermost first, from this level's root. */
        Provenance.Chain chain;

        Builder(Shared s, int id) {
            this.s = s;
            this.v = s.v;
            this.id = id;
            this.world = id == 0;
            this.provenance = s.provenanceMaterials == null ? null : new Provenance(s.provenanceMaterials);
        }

        /** Adds what group g places under {@code parent} (g's space → this level's). */
        void add(Group g, Affine parent) { add(g, parent, true); }

        /** As {@link #add(Group, Affine)}; {@code withPlanes} false: none of g's planes (see {@link Instance#planes()}). */
        void add(Group g, Affine parent, boolean withPlanes) {
            boolean top = parent.isIdentity();
            Affine lastS = null, lastWorld = null;
            for (Surface sf : g.surfaces()) {
                // consecutive surfaces mostly share one CMT object: compose it once
                if (sf.transform() != lastS) {
                    lastS = sf.transform();
                    lastWorld = top ? lastS : parent.times(lastS);
                }
                if (sf instanceof Sphere sp) sphere(sp, lastWorld);
                else if (sf instanceof Plane pl && world && withPlanes) plane(pl, lastWorld); // a nested level's: see planes()
            }
            for (Map.Entry<Affine, Integer> e : s.meshes(g).entrySet()) {
                Affine t = e.getKey();
                instance(e.getValue(), top ? t : parent.times(t));
            }
            for (Instance i : g.instances()) {
                Counts c = s.counts(i.model());
                boolean planes = world && withPlanes && i.planes() && c.planes() > 0;
                if (c.bounded() == 0 && !planes) continue; // places nothing here
                Affine t = top ? i.transform() : parent.times(i.transform());
                Provenance.Chain outer = chain;
                if (provenance != null) chain = new Provenance.Chain(i, outer);
                if (s.flattenEverything || c.bounded() <= s.flattenSmall) {
                    add(i.model(), t, withPlanes && i.planes());
                } else {
                    if (planes) planes(i.model(), t);
                    int level = s.level(i.model());
                    if (level > 0) child(level, t);
                }
                chain = outer;
            }
        }

        /** Copies the planes that group g places under {@code toWorld} into the world (only planes: the rest is a level). */
        void planes(Group g, Affine toWorld) {
            for (Surface sf : g.surfaces()) if (sf instanceof Plane pl) plane(pl, toWorld.times(sf.transform()));
            for (Instance i : g.instances()) {
                if (!i.planes() || s.counts(i.model()).planes() == 0) continue;
                Provenance.Chain outer = chain;
                if (provenance != null) chain = new Provenance.Chain(i, outer);
                planes(i.model(), toWorld.times(i.transform()));
                chain = outer;
            }
        }

        /** The child instances placed so far, by level and transform: a second, identical one places nothing new. */
        private final java.util.Set<List<Object>> placedChildren = new java.util.HashSet<>();

        void child(int level, Affine toParent) {
            if (toParent.isSingular()) return; // flattened to nothing visible
            // The same level under the same transform places the same surfaces in the same
            // places, which a ray meets at the same t, where the first placed wins: the copy
            // adds nothing to the picture, but models that each place the one before twice
            // would make 2^k coincident copies that every ray through them must search.
            if (!placedChildren.add(List.of(level, toParent))) return;
            children.add(level, toParent);
            if (provenance != null) provenance.childChains.add(chain);
        }

        void instance(int mesh, Affine toWorld) {
            if (toWorld.isSingular()) return; // flattened to nothing visible
            instances.add(mesh, toWorld);
            if (provenance != null) provenance.instanceChains.add(chain);
        }

        void sphere(Sphere sp, Affine m) {
            Vec3 c = v.position(sp.vertex());
            double r = v.direction(sp.vertex()).length();
            Affine unitToWorld = m.times(Affine.translation(c.x(), c.y(), c.z())).times(Affine.scale(r, r, r));
            if (unitToWorld.isSingular()) return; // a radius far below the CMT's scale: nothing to see
            if (sph.length < (nSph + 1) * 12) {
                sph = Arrays.copyOf(sph, sph.length * 2);
                sphMat = Arrays.copyOf(sphMat, sphMat.length * 2);
            }
            unitToWorld.inverse().copyInto(sph, 12 * nSph);
            sphMat[nSph++] = s.material(sp.material());
            if (provenance != null) {
                provenance.spheres.add(sp);
                provenance.sphereChains.add(chain);
            }
        }

        void plane(Plane p, Affine m) {
            Vec3 n = m.inverse().applyTransposeToVector(v.direction(p.vertex()).normalized()).normalized();
            Vec3 q = m.applyToPoint(v.position(p.vertex()));
            if (n.isZero() || !Double.isFinite(n.x() + n.y() + n.z())) return;
            if (pln.length < (nPln + 1) * 6) {
                pln = Arrays.copyOf(pln, pln.length * 2);
                plnMat = Arrays.copyOf(plnMat, plnMat.length * 2);
            }
            put(pln, 6 * nPln, q);
            put(pln, 6 * nPln + 3, n);
            plnMat[nPln++] = s.material(p.material());
            if (provenance != null) {
                provenance.planes.add(p);
                provenance.planeChains.add(chain);
            }
        }

        static void put(double[] a, int o, Vec3 p) {
            a[o] = p.x();
            a[o + 1] = p.y();
            a[o + 2] = p.z();
        }
    }
}
