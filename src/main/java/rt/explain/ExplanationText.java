package rt.explain;

import java.math.BigDecimal;
import java.math.MathContext;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import rt.explain.PixelExplanation.Hit;
import rt.explain.PixelExplanation.LightTerm;
import rt.explain.PixelExplanation.Line;
import rt.explain.PixelExplanation.MaterialInForce;
import rt.explain.PixelExplanation.Occluder;
import rt.explain.PixelExplanation.Placement;
import rt.explain.PixelExplanation.Ray;
import rt.explain.PixelExplanation.Sample;
import rt.explain.PixelExplanation.ShadowRay;
import rt.explain.PixelExplanation.SourceRef;
import rt.math.Vec3;
import rt.render.PixelReplay.Adaptive;

/**
 * A {@link PixelExplanation} as readable text: the ray tree indented by depth, numbers to 6
 * significant digits (the JSON form has them exactly), plain ASCII.
 */
public final class ExplanationText {
    private static final String INDENT = "  ";
    private static final MathContext DIGITS = new MathContext(6);

    private final StringBuilder out = new StringBuilder();

    private ExplanationText() {}

    /** The explanation as lines of text, each ending in a newline. */
    public static String of(PixelExplanation e) {
        ExplanationText t = new ExplanationText();
        t.pixel(e);
        return t.out.toString();
    }

    private void pixel(PixelExplanation e) {
        int n = e.samples().size();
        line(0, "pixel (" + e.x() + ", " + e.y() + ") of " + e.width() + "x" + e.height() + ", "
                + e.mode().name().toLowerCase(Locale.ROOT) + " mode, " + (e.adaptive() != null ? "adaptive sampling, " : "")
                + n + (n == 1 ? " sample" : " samples"));
        if (e.adaptive() != null) adaptive(e.adaptive());
        for (int k = 0; k < n; k++) {
            Sample s = e.samples().get(k);
            line(0, (n == 1 ? "sample" : "sample " + (k + 1) + " of " + n) + " at image position (" + num(s.sx()) + ", "
                    + num(s.sy()) + ")");
            ray(1, s.ray());
        }
        int[] b = e.bytes();
        String bytes = "(" + b[0] + ", " + b[1] + ", " + b[2] + ")";
        if (n == 1) {
            line(0, "rgb = round(255 * colour) = " + bytes);
        } else {
            line(0, "mean of the " + n + " sample colours " + vec(e.mean()));
            line(0, "rgb = round(255 * mean) = " + bytes);
        }
    }

    private void adaptive(Adaptive a) {
        String error = Double.isNaN(a.standardError()) ? "" : ", estimated error " + num(a.standardError());
        line(0, "adaptive: refined to level " + a.level() + " (" + a.sampleCount() + (a.level() == 0 ? " sample" : " samples")
                + ", at most " + (1 << (2 * a.maxLevel())) + "); at the end contrast " + num(a.contrast()) + error
                + " (8-bit levels), threshold " + num(a.threshold()));
        String why;
        if (a.level() == a.maxLevel()) why = "the sample budget (--spp) is spent";
        else if (a.level() == 0) why = "its contrast with its neighbours does not exceed the threshold";
        else why = "the estimated error of its mean" + (a.level() == 1 ? ", and its contrast," : "") + " does not exceed the threshold";
        line(1, "stopped there: " + why);
    }

    private void ray(int d, Ray r) {
        line(d, r.kind() + " ray" + (r.depth() == 0 ? "" : " (depth " + r.depth() + ")") + ": origin " + vec(r.origin())
                + ", direction " + vec(r.direction()));
        Hit h = r.hit();
        if (h == null) {
            line(d + 1, "misses everything: black");
            line(d + 1, "colour " + vec(r.colour()));
            return;
        }
        hit(d + 1, h);
        line(d + 1, "ambient k_a * I = " + vec(r.ambient()));
        for (LightTerm l : r.lights()) light(d + 1, l);
        if (r.reflection() != null) {
            line(d + 1, "mirror, weighted by k_s " + vec(h.material().ks()) + ":");
            ray(d + 2, r.reflection());
            Vec3 ks = h.material().ks(), c = r.reflection().colour();
            line(d + 1, "mirror term k_s * mirror colour = " + vec(new Vec3(ks.x() * c.x(), ks.y() * c.y(), ks.z() * c.z())));
        } else {
            line(d + 1, "no mirror ray: " + r.noReflection());
        }
        line(d + 1, "sum " + vec(r.sum()));
        List<String> clamps = clamps(r.sum(), r.colour());
        if (!clamps.isEmpty()) line(d + 1, "clamped to [0, 1]: " + String.join(", ", clamps));
        line(d + 1, "colour " + vec(r.colour()));
    }

    private void hit(int d, Hit h) {
        // a sphere has an outside and an inside; a triangle or plane a front (where its normal points) and a back
        boolean sphere = h.surface().type().equals("ss");
        line(d, "hit " + source(h.surface()) + " at t = " + num(h.t()) + ", point " + vec(h.point()) + ", from the "
                + (h.outside() ? (sphere ? "outside" : "front") : (sphere ? "inside" : "back") + " (normals flipped to face the ray)"));
        placements(d + 1, h.surface());
        if (h.curved()) {
            double len = h.normal().length();
            line(d + 1, "curved triangle, corner weights " + vec(h.barycentric()));
            line(d + 1, "shading normal " + vec(h.normal()) + ", length " + num(len)
                    + (len == 1 ? "" : " (the blend of the corner normals, not renormalised)"));
            line(d + 1, "geometric normal " + vec(h.geometricNormal()));
        } else {
            line(d + 1, "normal " + vec(h.normal()));
        }
        MaterialInForce m = h.material();
        line(d + 1, "material k_a " + vec(m.ka()) + " " + set(m.am()) + ", k_d " + vec(m.kd()) + " " + set(m.dm())
                + ", k_s " + vec(m.ks()) + " p " + num(m.p()) + " " + set(m.sm()));
    }

    private void placements(int d, SourceRef s) {
        if (s.placedBy().isEmpty()) return;
        List<String> chain = new ArrayList<>();
        for (Placement p : s.placedBy()) chain.add("model '" + p.model() + "' placed at " + p.line().at());
        line(d, "in " + String.join(", in ", chain));
    }

    private static String set(Line l) { return l.isNone() ? "(initial)" : "(" + l.at() + ")"; }

    private static String source(SourceRef s) { return s.type() + " " + s.line().at(); }

    private void light(int d, LightTerm l) {
        String head = "light " + l.type() + " " + l.line().at() + ", intensity " + num(l.intensity());
        if (l.l() == null) {
            line(d, head + ": " + l.note());
            return;
        }
        line(d, head + ": l " + vec(l.l()) + ", n.l " + num(l.nl()) + (l.faces() ? "" : ": " + l.note()));
        if (!l.faces()) return;
        if (l.shadow() != null) shadow(d + 1, l.shadow());
        if (l.shadowed()) {
            line(d + 1, l.note());
            return;
        }
        line(d + 1, "diffuse  + " + vec(l.diffuse()));
        line(d + 1, "specular + " + vec(l.specular()) + (Double.isNaN(l.nh()) ? "" : " (n.h " + num(l.nh()) + ")"));
        if (!l.note().equals("lit")) line(d + 1, l.note());
    }

    private void shadow(int d, ShadowRay s) {
        String range = "t in (" + num(s.tMin()) + ", " + (Double.isInfinite(s.tMax()) ? "inf" : num(s.tMax())) + ")";
        String verdict;
        if (!s.occluded()) verdict = "nothing in the way";
        else if (s.occluder() == null) verdict = "blocked";
        else verdict = "blocked by " + occluder(s.occluder());
        line(d, "shadow ray: origin " + vec(s.origin()) + ", direction " + vec(s.direction()) + ", " + range + ": " + verdict);
        if (s.occluder() != null) placements(d + 1, s.occluder().surface());
        for (Occluder o : s.excluded()) {
            line(d + 1, "not counted (t <= " + num(s.tMin()) + "): " + occluder(o));
        }
    }

    private static String occluder(Occluder o) {
        return source(o.surface()) + " at t = " + num(o.t()) + (o.self() ? " (the surface itself)" : "");
    }

    private static List<String> clamps(Vec3 sum, Vec3 colour) {
        List<String> out = new ArrayList<>();
        String[] names = {"red", "green", "blue"};
        double[] s = {sum.x(), sum.y(), sum.z()}, c = {colour.x(), colour.y(), colour.z()};
        for (int i = 0; i < 3; i++) if (s[i] != c[i]) out.add(names[i] + " " + num(s[i]) + " -> " + num(c[i]));
        return out;
    }

    private void line(int depth, String text) {
        for (int i = 0; i < depth; i++) out.append(INDENT);
        out.append(text).append('\n');
    }

    static String vec(Vec3 v) { return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")"; }

    /** v to 6 significant digits, without trailing zeros; whole numbers as integers; tiny and huge ones with an exponent. */
    static String num(double v) {
        if (Double.isNaN(v)) return "NaN";
        if (Double.isInfinite(v)) return v > 0 ? "inf" : "-inf";
        if (v == 0) return "0";
        BigDecimal d = new BigDecimal(v).round(DIGITS).stripTrailingZeros();
        double a = Math.abs(v);
        if (a >= 1e-4 && a < 1e9) return d.toPlainString();
        // d = unscaled · 10^-scale: write it as m.mmm e(exponent)
        String digits = d.unscaledValue().abs().toString();
        int exponent = digits.length() - 1 - d.scale();
        String mantissa = digits.length() == 1 ? digits : digits.charAt(0) + "." + digits.substring(1);
        return (v < 0 ? "-" : "") + mantissa + "e" + exponent;
    }
}
