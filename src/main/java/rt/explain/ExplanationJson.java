package rt.explain;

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
 * A {@link PixelExplanation} as one JSON document on one line, for tools and tests. Numbers
 * are exact (they read back as the renderer's doubles); a line is {@code "line"} (the number
 * messages give it) with {@code "at"} ({@code FILE:LINE} or {@code rts:LINE}); an unbounded
 * shadow ray has {@code "t_max": null}. The fields are listed in docs/explain.md.
 */
public final class ExplanationJson {
    private final JsonWriter w = new JsonWriter();

    private ExplanationJson() {}

    /** The document, without a trailing newline. */
    public static String of(PixelExplanation e) {
        ExplanationJson j = new ExplanationJson();
        j.pixel(e);
        return j.w.toString();
    }

    private void pixel(PixelExplanation e) {
        w.beginObject();
        w.name("pixel").beginArray().value(e.x()).value(e.y()).endArray();
        w.name("image").beginArray().value(e.width()).value(e.height()).endArray();
        w.name("mode").value(e.mode().name().toLowerCase(Locale.ROOT));
        w.name("spp").value(e.samplesPerPixel());
        w.name("adaptive");
        adaptive(e.adaptive());
        int[] b = e.bytes();
        w.name("rgb").beginArray().value(b[0]).value(b[1]).value(b[2]).endArray();
        w.name("mean");
        vec(e.mean());
        w.name("samples").beginArray();
        for (Sample s : e.samples()) ray(s.ray(), s);
        w.endArray();
        w.endObject();
    }

    private void adaptive(Adaptive a) {
        if (a == null) {
            w.nullValue();
            return;
        }
        w.beginObject();
        w.name("level").value(a.level());
        w.name("samples").value(a.sampleCount());
        w.name("max_samples").value(1L << (2 * a.maxLevel()));
        w.name("contrast").value(a.contrast());
        w.name("standard_error").value(a.standardError());
        w.name("threshold").value(a.threshold());
        w.endObject();
    }

    /** A ray node; {@code sample} is the sample a camera ray belongs to (null for mirror rays). */
    private void ray(Ray r, Sample sample) {
        w.beginObject();
        w.name("kind").value(r.kind());
        w.name("depth").value(r.depth());
        if (sample != null) w.name("position").beginArray().value(sample.sx()).value(sample.sy()).endArray();
        w.name("origin");
        vec(r.origin());
        w.name("direction");
        vec(r.direction());
        w.name("hit");
        hit(r.hit());
        w.name("ambient");
        vec(r.ambient());
        w.name("lights").beginArray();
        for (LightTerm l : r.lights()) light(l);
        w.endArray();
        w.name("reflection");
        if (r.reflection() == null) w.nullValue();
        else ray(r.reflection(), null);
        w.name("no_reflection").value(r.noReflection());
        w.name("sum");
        vec(r.sum());
        w.name("colour");
        vec(r.colour());
        w.endObject();
    }

    private void hit(Hit h) {
        if (h == null) {
            w.nullValue();
            return;
        }
        w.beginObject();
        source(h.surface());
        w.name("t").value(h.t());
        w.name("point");
        vec(h.point());
        w.name("normal");
        vec(h.normal());
        w.name("normal_length").value(h.normal().length());
        w.name("geometric_normal");
        vec(h.geometricNormal());
        w.name("curved").value(h.curved());
        w.name("barycentric");
        vec(h.barycentric());
        w.name("side").value(h.outside() ? "outside" : "inside");
        w.name("material");
        material(h.material());
        w.endObject();
    }

    /** The members naming a surface: type, line, where, and the instances that placed it. */
    private void source(SourceRef s) {
        w.name("surface").value(s.type());
        line(s.line());
        w.name("placed_by").beginArray();
        for (Placement p : s.placedBy()) {
            w.beginObject();
            w.name("model").value(p.model());
            line(p.line());
            w.endObject();
        }
        w.endArray();
    }

    private void line(Line l) {
        if (l.isNone()) {
            w.name("line").nullValue();
            w.name("at").nullValue();
        } else {
            w.name("line").value(l.line());
            w.name("at").value(l.at());
        }
    }

    private void material(MaterialInForce m) {
        w.beginObject();
        w.name("ka");
        vec(m.ka());
        w.name("kd");
        vec(m.kd());
        w.name("ks");
        vec(m.ks());
        w.name("p").value(m.p());
        w.name("set_by").beginObject();
        setBy("am", m.am());
        setBy("dm", m.dm());
        setBy("sm", m.sm());
        w.endObject();
        w.endObject();
    }

    /** The line that set part of a material: {"line", "at"}, or null for the initial value. */
    private void setBy(String name, Line l) {
        w.name(name);
        if (l.isNone()) {
            w.nullValue();
            return;
        }
        w.beginObject();
        line(l);
        w.endObject();
    }

    private void light(LightTerm l) {
        w.beginObject();
        w.name("type").value(l.type());
        line(l.line());
        w.name("intensity").value(l.intensity());
        w.name("l");
        vec(l.l());
        w.name("n_dot_l").value(l.nl());
        w.name("faces").value(l.faces());
        w.name("shadow_ray");
        shadow(l.shadow());
        w.name("shadowed").value(l.shadowed());
        Occluder o = l.shadowed() ? l.shadow().occluder() : null;
        w.name("occluder_line");
        if (o == null || o.surface().line().isNone()) w.nullValue();
        else w.value(o.surface().line().line());
        w.name("diffuse");
        vec(l.diffuse());
        w.name("specular");
        vec(l.specular());
        w.name("n_dot_h").value(l.nh());
        w.name("note").value(l.note());
        w.endObject();
    }

    private void shadow(ShadowRay s) {
        if (s == null) {
            w.nullValue();
            return;
        }
        w.beginObject();
        w.name("origin");
        vec(s.origin());
        w.name("direction");
        vec(s.direction());
        w.name("t_min").value(s.tMin());
        w.name("t_max").value(s.tMax()); // null when unbounded (a directional light)
        w.name("occluded").value(s.occluded());
        w.name("occluder");
        occluder(s.occluder());
        w.name("excluded").beginArray();
        for (Occluder o : s.excluded()) occluder(o);
        w.endArray();
        w.endObject();
    }

    private void occluder(Occluder o) {
        if (o == null) {
            w.nullValue();
            return;
        }
        w.beginObject();
        source(o.surface());
        w.name("t").value(o.t());
        w.name("self").value(o.self());
        w.endObject();
    }

    private void vec(Vec3 v) {
        if (v == null) {
            w.nullValue();
            return;
        }
        w.beginArray().value(v.x()).value(v.y()).value(v.z()).endArray();
    }
}
