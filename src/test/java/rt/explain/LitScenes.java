package rt.explain;

import java.util.Locale;
import java.util.SplittableRandom;

/**
 * Random valid scenes for the explanation tests, drawn from one seed: spheres (round and,
 * under hx, ellipsoids), planes, flat and curved triangles, a model instanced several times
 * and nested in another, point and directional lights (some of intensity 0, some grazing),
 * mirrors of every strength, all settings flags and depths, transforms (tx, rx, hx, ux, ix),
 * and surfaces in near contact, so that reference mode's 0.001 rule has occluders to let
 * through.
 */
final class LitScenes {
    private LitScenes() {}

    static String scene(long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        Text t = new Text(r);
        t.line("## generated scene " + seed);
        t.line("se " + flag(r, "d") + " " + flag(r, "s") + " " + flag(r, "a") + " " + pick(r, 0, 1, 1, 2, 3, 4, 5, 70)
                + " " + t.unit());
        // the eye looks at a point near the middle of the scene
        double ex = r.nextDouble(-4, 4), ey = r.nextDouble(1, 5), ez = r.nextDouble(6, 10);
        int eye = t.vertex(t.num(ex, ex), t.num(ey, ey), t.num(ez, ez), t.num(-ex - 1, -ex + 1), t.num(-ey - 0.5, -ey + 0.5),
                t.num(-ez - 1, -ez + 1));
        t.line("cc " + eye);
        for (int k = 1 + r.nextInt(4); k > 0; k--) {
            if (r.nextInt(3) == 0) {
                int v = t.vertex(0, 0, 0, t.num(-1, 1), t.num(-1, -0.05), t.num(-1, 1));
                t.line("dl " + v + " " + (r.nextInt(8) == 0 ? "0" : t.unit()));
            } else {
                int v = t.vertex(t.num(-8, 8), t.num(0.5, 9), t.num(-6, 8), 0, 0, 0);
                t.line("pl " + v + " " + (r.nextInt(8) == 0 ? "0" : t.unit()));
            }
        }
        if (r.nextInt(4) != 0) { // a floor
            t.material();
            int v = t.vertex(0, -1, 0, t.num(-0.2, 0.2), 1, t.num(-0.2, 0.2));
            t.line("ps " + v);
        }
        for (int k = r.nextInt(7); k > 0; k--) {
            t.material();
            t.transform();
            double radius = r.nextDouble(0.2, 1.5);
            // some resting on the floor: contact shadows
            double y = r.nextBoolean() ? -1 + radius + r.nextDouble(-0.0005, 0.0005) : r.nextDouble(-0.5, 3);
            int v = t.vertex(t.num(-3, 3), String.format(Locale.ROOT, "%.4f", y), t.num(-3, 2),
                    String.format(Locale.ROOT, "%.4f", radius), 0, 0);
            t.line("ss " + v);
        }
        for (int k = r.nextInt(8); k > 0; k--) {
            t.material();
            t.transform();
            t.triangle(r.nextBoolean());
        }
        if (r.nextInt(3) != 0) { // a model, instanced directly and through another model
            t.line("ix");
            t.line("so piece");
            t.material();
            t.triangle(true);
            t.triangle(false);
            if (r.nextBoolean()) {
                int v = t.vertex(t.num(-1, 1), t.num(0, 1), t.num(-1, 1), t.num(0.2, 0.6), 0, 0);
                t.line("ss " + v);
            }
            t.line("eo h");
            t.line("so pair");
            t.line("tx " + t.num(-1, 1) + " 0 " + t.num(-1, 1));
            t.line("io piece");
            t.line("rx 0 " + t.num(0, 360) + " 0");
            t.line("io piece");
            t.line("eo " + (r.nextBoolean() ? "h" : "x"));
            for (int k = 1 + r.nextInt(3); k > 0; k--) {
                t.line("ix");
                t.transform();
                t.line(r.nextBoolean() ? "io piece" : "io pair");
            }
        }
        return t.sb.toString();
    }

    private static String flag(SplittableRandom r, String on) { return r.nextInt(5) == 0 ? "x" : on; }

    private static int pick(SplittableRandom r, int... values) { return values[r.nextInt(values.length)]; }

    /** The scene text being written, with its vertex count. */
    private static final class Text {
        final SplittableRandom r;
        final StringBuilder sb = new StringBuilder();
        int vertices;

        Text(SplittableRandom r) { this.r = r; }

        void line(String s) { sb.append(s).append('\n'); }

        String num(double lo, double hi) { return String.format(Locale.ROOT, "%.4f", lo == hi ? lo : r.nextDouble(lo, hi)); }

        String unit() { return num(0, 1); }

        int vertex(Object x, Object y, Object z, Object dx, Object dy, Object dz) {
            line("vv " + x + " " + y + " " + z + " " + dx + " " + dy + " " + dz);
            return vertices++;
        }

        void material() {
            if (r.nextInt(3) != 0) line("am " + unit() + " " + unit() + " " + unit());
            if (r.nextInt(3) != 0) line("dm " + unit() + " " + unit() + " " + unit());
            if (r.nextInt(3) != 0) {
                String ks = switch (r.nextInt(5)) {
                    case 0 -> "0 0 0";
                    case 1 -> "1 1 1";
                    case 2 -> "0.0008 0.0001 0.0005"; // faint mirrors: the stop rule ends their chains
                    default -> unit() + " " + unit() + " " + unit();
                };
                line("sm " + ks + " " + (1 + r.nextInt(128)));
            }
        }

        void transform() {
            switch (r.nextInt(7)) {
                case 0 -> line("tx " + num(-2, 2) + " " + num(-1, 1) + " " + num(-2, 2));
                case 1 -> line("rx " + num(-90, 90) + " " + num(0, 360) + " " + num(-90, 90));
                case 2 -> line("hx " + num(0.5, 2) + " " + num(-0.5, 0.5) + " 0 " + num(-1, 1) + " 0 " + num(0.5, 2) + " 0 0 0 "
                        + num(-0.5, 0.5) + " " + num(0.5, 2) + " " + num(-1, 1));
                case 3 -> line("ux");
                case 4 -> line("ix");
                default -> { }
            }
        }

        /** A triangle near the middle of the scene, curved (random corner normals) or flat; sometimes lying just above the floor. */
        void triangle(boolean curved) {
            boolean low = r.nextInt(3) == 0;
            double cx = r.nextDouble(-3, 3), cz = r.nextDouble(-3, 2), cy = low ? -1 + r.nextDouble(0.0001, 0.002) : r.nextDouble(-1, 3);
            int first = vertices;
            for (int c = 0; c < 3; c++) {
                double x = cx + r.nextDouble(-2, 2), z = cz + r.nextDouble(-2, 2);
                double y = low ? cy : cy + r.nextDouble(-1, 1);
                String dir = curved ? num(-0.5, 0.5) + " " + num(0.2, 1) + " " + num(-0.5, 0.5) : "0 0 0";
                line(String.format(Locale.ROOT, "vv %.4f %.4f %.4f %s", x, y, z, dir));
                vertices++;
            }
            line("ts " + first + " " + (first + 1) + " " + (first + 2));
        }
    }
}
