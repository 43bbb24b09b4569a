package rt.parse;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.ByteArrayInputStream;
import java.io.SequenceInputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Test;
import rt.math.Affine;
import rt.math.Vec3;
import rt.scene.Camera;
import rt.scene.Group;
import rt.scene.Light;
import rt.scene.Material;
import rt.scene.Plane;
import rt.scene.Scene;
import rt.scene.Settings;
import rt.scene.Sphere;
import rt.scene.Surface;
import rt.scene.Triangles;

class SceneReaderTest {
    static ReadResult read(String... lines) {
        return SceneReader.read(String.join("\n", lines) + "\n");
    }

    static List<String> messages(ReadResult r) {
        return r.diagnostics().stream().map(Diagnostic::format).toList();
    }

    @Nested
    class Lines {
        @Test
        void emptyInputGivesTheDefaultScene() {
            ReadResult r = SceneReader.read("");
            assertThat(r.diagnostics()).isEmpty();
            assertThat(r.scene().camera()).isEqualTo(Camera.DEFAULT);
            assertThat(r.scene().settings()).isEqualTo(Settings.DEFAULT);
            assertThat(r.scene().root().surfaces()).isEmpty();
            assertThat(r.scene().lights()).isEmpty();
        }

        @Test
        void commentsBlankLinesAndWhitespaceAreAccepted() {
            ReadResult r = SceneReader.read("## a comment\n\n   \t\n  ##indented comment\r\n\tvv\t1  2 3   0 0 1  \r\nss 0\n");
            assertThat(r.diagnostics()).isEmpty();
            assertThat(r.scene().vertices().count()).isEqualTo(1);
            assertThat(r.scene().vertices().position(0)).isEqualTo(new Vec3(1, 2, 3));
            assertThat(r.scene().root().surfaces()).hasSize(1);
        }

        @Test
        void lastLineWithoutLineEndIsRead() {
            ReadResult r = SceneReader.read("vv 0 0 0 1 0 0\nss 0");
            assertThat(r.scene().root().surfaces()).hasSize(1);
            assertThat(r.lines()).isEqualTo(2);
        }

        @Test
        void unknownLineTypeIsAWarningWithItsLineNumber() {
            ReadResult r = read("## one", "xx 1 2", "VV 0 0 0 0 0 0", "#single");
            assertThat(messages(r)).containsExactly(
                    "rts:2: warning: unknown line type 'xx'; line ignored",
                    "rts:3: warning: unknown line type 'VV'; line ignored",
                    "rts:4: warning: unknown line type '#single'; line ignored");
        }

        @Test
        void tooFewFieldsIgnoreTheLine() {
            ReadResult r = read("vv 1 2 3", "am 1 1");
            assertThat(r.scene().vertices().count()).isZero();
            assertThat(messages(r)).containsExactly(
                    "rts:1: warning: vv needs 6 fields (x y z dx dy dz), found 3; line ignored",
                    "rts:2: warning: am needs 3 fields (r g b), found 2; line ignored");
        }

        @Test
        void extraFieldsWarnButTheLineIsUsed() {
            ReadResult r = read("vv 1 2 3 0 0 1 extra", "ss 0 junk");
            assertThat(r.scene().vertices().count()).isEqualTo(1);
            assertThat(r.scene().root().surfaces()).hasSize(1);
            assertThat(messages(r)).containsExactly("rts:1: warning: vv: 1 extra field ignored",
                    "rts:2: warning: ss: 1 extra field ignored");
        }

        @Test
        void numbersAcceptDecimalsAndExponentsButNotNanInfinityOrHex() {
            ReadResult r = read("vv +1.5 -.5 2. 1e2 -2.5E-1 0012.0000", "vv NaN 0 0 0 0 0", "vv Infinity 0 0 0 0 0",
                    "vv 0x1p3 0 0 0 0 0", "vv 1.0d 0 0 0 0 0", "vv 1e999 0 0 0 0 0", "vv 1..2 0 0 0 0 0", "vv - 0 0 0 0 0");
            assertThat(r.scene().vertices().count()).isEqualTo(1);
            assertThat(r.scene().vertices().position(0)).isEqualTo(new Vec3(1.5, -0.5, 2));
            assertThat(r.scene().vertices().direction(0)).isEqualTo(new Vec3(100, -0.25, 12));
            assertThat(r.diagnostics()).hasSize(7).allMatch(d -> d.text().contains("is not a finite decimal number"));
        }

        @Test
        void decimalsParseToTheNearestDouble() {
            ReadResult r = read("vv 0.1 9999.9999 -0.0001 123456789.123456789 3.14159265358979323846 1e-5");
            var v = r.scene().vertices();
            assertThat(v.component(0, 0)).isEqualTo(0.1);
            assertThat(v.component(0, 1)).isEqualTo(9999.9999);
            assertThat(v.component(0, 2)).isEqualTo(-0.0001);
            assertThat(v.component(0, 3)).isEqualTo(123456789.123456789);
            assertThat(v.component(0, 4)).isEqualTo(Math.PI);
            assertThat(v.component(0, 5)).isEqualTo(1e-5);
        }

        @Test
        void binaryBytesAreReportedPrintably() {
            byte[] bytes = {'z', 'z', 1, (byte) 0xff, '\n'};
            ReadResult r = SceneReader.read(new String(bytes, StandardCharsets.ISO_8859_1));
            assertThat(r.diagnostics()).hasSize(1);
            assertThat(r.diagnostics().get(0).line()).isEqualTo(1);
        }

        @Test
        void concatenatedStreamsNumberLinesContinuously() throws Exception {
            var a = new ByteArrayInputStream("vv 0 0 0 1 0 0\n".getBytes());
            var b = new ByteArrayInputStream("ss 0\nbogus\n".getBytes());
            ReadResult r = SceneReader.read(new SequenceInputStream(a, b));
            assertThat(r.scene().root().surfaces()).hasSize(1);
            assertThat(messages(r)).containsExactly("rts:3: warning: unknown line type 'bogus'; line ignored");
        }
    }

    @Nested
    class Materials {
        @Test
        void defaultsAreThoseOfTheSpec() {
            Surface s = read("vv 0 0 0 1 0 0", "ss 0").scene().root().surfaces().get(0);
            assertThat(s.material()).isEqualTo(new Material(new Vec3(0.2, 0.2, 0.2), new Vec3(1, 1, 1), new Vec3(1, 1, 1), 64));
        }

        @Test
        void eachSurfaceKeepsTheMaterialCurrentWhenItWasRead() {
            Group g = read("vv 0 0 0 1 0 0", "am 0.1 0.2 0.3", "ss 0", "dm 0.4 0.5 0.6", "sm 0.7 0.8 0.9 12", "ss 0")
                    .scene().root();
            assertThat(g.surfaces().get(0).material())
                    .isEqualTo(new Material(new Vec3(0.1, 0.2, 0.3), new Vec3(1, 1, 1), new Vec3(1, 1, 1), 64, 2, 0, 0));
            assertThat(g.surfaces().get(1).material()) // with the lines that set each part (0: the initial value)
                    .isEqualTo(new Material(new Vec3(0.1, 0.2, 0.3), new Vec3(0.4, 0.5, 0.6), new Vec3(0.7, 0.8, 0.9), 12, 2, 4, 5));
        }

        @Test
        void coloursAndExponentAreClampedWithAWarning() {
            ReadResult r = read("vv 0 0 0 1 0 0", "am 1.5 -0.5 0.5", "sm 0 0 0 0.5", "ss 0", "sm 0 0 0 129", "ss 0",
                    "sm 0 0 0 2.5", "ss 0");
            var s = r.scene().root().surfaces();
            assertThat(s.get(0).material().ambient()).isEqualTo(new Vec3(1, 0, 0.5));
            assertThat(s.get(0).material().exponent()).isEqualTo(1);
            assertThat(s.get(1).material().exponent()).isEqualTo(128);
            assertThat(s.get(2).material().exponent()).isEqualTo(2.5);
            assertThat(messages(r)).containsExactly(
                    "rts:2: warning: am: red 1.5 is outside [0, 1]; clamped to 1",
                    "rts:2: warning: am: green -0.5 is outside [0, 1]; clamped to 0",
                    "rts:3: warning: sm: exponent 0.5 is outside [1, 128]; clamped to 1",
                    "rts:5: warning: sm: exponent 129 is outside [1, 128]; clamped to 128");
        }
    }

    @Nested
    class Surfaces {
        @Test
        void forwardReferencesResolveAfterTheLastLine() {
            ReadResult r = read("ts 0 1 2", "ss 3", "ps 3", "vv 0 0 0 0 0 1", "vv 1 0 0 0 0 1", "vv 0 1 0 0 0 1",
                    "vv 5 5 5 0 1 0");
            assertThat(r.diagnostics()).isEmpty();
            assertThat(r.scene().root().surfaces()).extracting(s -> s.getClass().getSimpleName())
                    .containsExactly("Sphere", "Plane");
            assertThat(r.scene().root().triangleCount()).isEqualTo(1);
        }

        @Test
        void anIndexBeyondTheLastVertexIsAnErrorAtTheReferringLine() {
            ReadResult r = read("vv 0 0 0 1 0 0", "ss 1", "ts 0 0 7", "pl 4 0.5", "cc 3");
            assertThat(r.scene().root().surfaces()).isEmpty();
            assertThat(r.scene().root().triangles()).isEmpty();
            assertThat(r.scene().lights()).isEmpty();
            assertThat(r.diagnostics()).extracting(Diagnostic::line).containsExactly(2, 3, 4, 5);
            assertThat(r.diagnostics()).allMatch(d -> d.severity() == Diagnostic.Severity.ERROR);
            assertThat(messages(r).get(0)).isEqualTo(
                    "rts:2: error: ss: vertex index 1 does not exist (the input has 1 vertices, 0..0); left out");
        }

        @Test
        void malformedIndicesIgnoreTheLine() {
            ReadResult r = read("vv 0 0 0 1 0 0", "ss -1", "ss 1.0", "ss a", "ts 0 0 x");
            assertThat(r.scene().root().surfaces()).isEmpty();
            assertThat(r.scene().root().triangles()).isEmpty();
            assertThat(r.diagnostics()).hasSize(4).allMatch(d -> d.text().contains("not a non-negative integer"));
        }

        @Test
        void degenerateSurfacesAreLeftOutWithAWarning() {
            ReadResult r = read("vv 0 0 0 0 0 0", "vv 1 0 0 0 0 0", "vv 2 0 0 0 0 0", "ss 0", "ps 0", "ts 0 1 2", "ts 0 0 1");
            assertThat(r.scene().root().surfaces()).isEmpty();
            assertThat(r.scene().root().triangles()).isEmpty();
            assertThat(messages(r)).containsExactly(
                    "rts:4: warning: ss: sphere of radius 0 (vertex 0 has a zero direction); left out",
                    "rts:5: warning: ps: plane normal is zero (vertex 0); left out",
                    "rts:6: warning: ts: triangle 0 1 2 has zero area; left out",
                    "rts:7: warning: ts: triangle 0 0 1 has zero area; left out");
        }

        @Test
        void surfacesRecordTheirLineAndIndices() {
            Group g = read("vv 0 0 0 0 0 1", "vv 1 0 0 0 0 1", "vv 0 1 0 0 0 1", "ts 2 1 0", "ss 1", "ps 0").scene().root();
            Triangles t = g.triangles().get(0);
            assertThat(List.of(t.corner(0, 0), t.corner(0, 1), t.corner(0, 2), t.line(0))).containsExactly(2, 1, 0, 4);
            assertThat(((Sphere) g.surfaces().get(0)).vertex()).isEqualTo(1);
            assertThat(((Plane) g.surfaces().get(1)).line()).isEqualTo(6);
        }

        @Test
        void trianglesAreKeptPerTransformInInputOrderWithTheirMaterials() {
            ReadResult r = read("vv 0 0 0 0 0 1", "vv 1 0 0 0 0 1", "vv 0 1 0 0 0 1",
                    "ts 0 1 2", "am 0.5 0.5 0.5", "ts 1 2 0", "tx 1 0 0", "ts 2 0 1", "ux", "ts 0 2 1", "ts 9 9 9");
            Scene s = r.scene();
            List<Triangles> t = s.root().triangles();
            assertThat(t).hasSize(2); // the identity's (lines 4, 6, 10) and the translation's (line 8)
            assertThat(t.get(0).transform().isIdentity()).isTrue();
            assertThat(t.get(0).count()).isEqualTo(3);
            assertThat(List.of(t.get(0).line(0), t.get(0).line(1), t.get(0).line(2))).containsExactly(4, 6, 10);
            assertThat(List.of(t.get(0).corner(1, 0), t.get(0).corner(2, 1))).containsExactly(1, 2);
            assertThat(t.get(1).count()).isEqualTo(1);
            assertThat(t.get(1).line(0)).isEqualTo(8);
            assertThat(s.materials().get(t.get(0).material(0))).isEqualTo(Material.DEFAULT);
            assertThat(s.materials().get(t.get(0).material(1)).ambient()).isEqualTo(new Vec3(0.5, 0.5, 0.5));
            assertThat(t.get(1).material(0)).isEqualTo(t.get(0).material(1));
            assertThat(messages(r)).containsExactly(
                    "rts:11: error: ts: vertex index 9 does not exist (the input has 3 vertices, 0..2); left out",
                    "rts:11: error: ts: vertex index 9 does not exist (the input has 3 vertices, 0..2); left out",
                    "rts:11: error: ts: vertex index 9 does not exist (the input has 3 vertices, 0..2); left out");
        }
    }

    @Nested
    class SettingsLightsCamera {
        @Test
        void onlyTheLastValidSettingsLineCounts() {
            ReadResult r = read("se x x x 0 0.1", "se d x a 7 0.25", "se d s");
            assertThat(r.scene().settings()).isEqualTo(new Settings(true, false, true, 7, 0.25));
            assertThat(r.diagnostics()).hasSize(1);
        }

        @Test
        void flagsAcceptAnySingleCharacterAsOnWithAWarning() {
            ReadResult r = read("se D y X 2 1.5");
            assertThat(r.scene().settings()).isEqualTo(new Settings(true, true, false, 2, 1));
            assertThat(messages(r)).containsExactly(
                    "rts:1: warning: se: flag 'D' is neither 'd' nor 'x'; taken as on",
                    "rts:1: warning: se: flag 'y' is neither 's' nor 'x'; taken as on",
                    "rts:1: warning: se: ambient intensity 1.5 is outside [0, 1]; clamped to 1");
        }

        @Test
        void malformedSettingsAreIgnored() {
            ReadResult r = read("se dd s a 1 1", "se d s a -1 1", "se d s a 1.5 1", "se d s a 1 x");
            assertThat(r.scene().settings()).isEqualTo(Settings.DEFAULT);
            assertThat(r.diagnostics()).hasSize(4);
        }

        @Test
        void hugeMirrorDepthIsKept() {
            assertThat(read("se d s a 1000000000 1").scene().settings().mirrorDepth()).isEqualTo(1_000_000_000L);
        }

        @Test
        void lightsTakePositionOrUnitDirection() {
            ReadResult r = read("vv 1 2 3 0 0 -2", "pl 0 0.5", "dl 0 1.5", "vv 0 0 0 0 0 0", "dl 1 1");
            assertThat(r.scene().lights()).containsExactly(new Light.Point(new Vec3(1, 2, 3), 0.5, 2),
                    new Light.Directional(new Vec3(0, 0, -1), 1, 3));
            assertThat(messages(r)).containsExactly(
                    "rts:3: warning: dl: intensity 1.5 is outside [0, 1]; clamped to 1",
                    "rts:5: warning: dl: light direction is zero (vertex 1); left out");
        }

        @Test
        void cameraBuildsTheSpecFrame() {
            Camera c = read("vv 1 2 3 1 0 0", "cc 0").scene().camera();
            assertThat(c.eye()).isEqualTo(new Vec3(1, 2, 3));
            // looking along +x: w = −x, u ∥ x × y = +z, v = w × u = +y
            assertThat(c.w()).isEqualTo(new Vec3(-1, 0, 0));
            assertThat(c.u()).isEqualTo(new Vec3(0, 0, 1));
            assertThat(c.v()).isEqualTo(new Vec3(0, 1, 0));
        }

        @Test
        void theLastValidCameraCountsAndVerticalOnesAreErrors() {
            ReadResult r = read("vv 0 0 0 0 0 -1", "vv 0 5 0 0 -3 0", "vv 0 0 0 0 0 0", "cc 0", "cc 1", "cc 2");
            assertThat(r.scene().camera().eye()).isEqualTo(Vec3.ZERO);
            assertThat(r.scene().camera().w()).isEqualTo(new Vec3(0, 0, 1));
            assertThat(messages(r)).containsExactly(
                    "rts:5: error: cc: view direction (0, -3, 0) is vertical, so the camera's right axis d x (0,1,0)"
                            + " is undefined; line ignored",
                    "rts:6: error: cc: view direction (0, 0, 0) is zero, so the camera's right axis d x (0,1,0)"
                            + " is undefined; line ignored");
        }

        @Test
        void aCameraMayReferToALaterVertex() {
            ReadResult r = read("cc 0", "vv 0 0 9 0 0 -1");
            assertThat(r.scene().camera().eye()).isEqualTo(new Vec3(0, 0, 9));
        }
    }

    @Nested
    class Transforms {
        private Affine cmtOf(String... lines) {
            String[] all = new String[lines.length + 2];
            all[0] = "vv 0 0 0 1 0 0";
            System.arraycopy(lines, 0, all, 1, lines.length);
            all[all.length - 1] = "ss 0";
            Group g = read(all).scene().root();
            return g.surfaces().get(0).transform();
        }

        @Test
        void transformsMultiplyOnTheRight() {
            Affine c = cmtOf("tx 1 0 0", "hx 2 0 0 0 0 2 0 0 0 0 2 0");
            // C = T·S: the scale applies to the vertex first
            assertThat(c.applyToPoint(new Vec3(1, 1, 1))).isEqualTo(new Vec3(3, 2, 2));
        }

        @Test
        void rotationIsRzRxRyInDegrees() {
            Affine c = cmtOf("rx 90 90 0");
            // R_y(90) first: x → −z; then R_x(90): −z → y
            Vec3 p = c.applyToPoint(new Vec3(1, 0, 0));
            assertThat(p.x()).isCloseTo(0, within(1e-15));
            assertThat(p.y()).isCloseTo(1, within(1e-15));
            assertThat(p.z()).isCloseTo(0, within(1e-15));
        }

        @Test
        void undoRemovesTheMostRecentActiveTransformAndClearForgetsHistory() {
            assertThat(cmtOf("tx 1 0 0", "tx 0 2 0", "ux")).isEqualTo(Affine.translation(1, 0, 0));
            assertThat(cmtOf("tx 1 0 0", "tx 0 2 0", "ux", "ux")).isEqualTo(Affine.IDENTITY);
            assertThat(cmtOf("ux", "ux")).isEqualTo(Affine.IDENTITY);
            assertThat(cmtOf("tx 1 0 0", "ix", "ux", "tx 0 0 3")).isEqualTo(Affine.translation(0, 0, 3));
        }

        @Test
        void undoAfterASingularMatrixRestoresThePreviousTransform() {
            assertThat(cmtOf("tx 1 0 0", "hx 0 0 0 0 0 0 0 0 0 0 0 0", "ux")).isEqualTo(Affine.translation(1, 0, 0));
        }

        @Test
        void surfacesUnderASingularTransformAreLeftOut() {
            ReadResult r = read("vv 0 0 0 1 0 0", "hx 1 0 0 0 0 0 0 0 0 0 1 0", "ss 0");
            assertThat(r.scene().root().surfaces()).isEmpty();
            assertThat(messages(r)).containsExactly("rts:3: warning: the transform current at this line is singular"
                    + " (it flattens space); surface left out");
        }

        @Test
        void malformedTransformsAreIgnored() {
            ReadResult r = read("tx 1 2", "rx a b c", "hx 1 2 3", "ux 5");
            assertThat(r.diagnostics()).extracting(Diagnostic::line).containsExactly(1, 2, 3, 4);
        }
    }

    @Nested
    class Models {
        @Test
        void aVisibleModelPlacesOneCopyAndAHiddenOneNone() {
            Scene s = read("vv 0 0 0 1 0 0", "so a", "ss 0", "eo x", "so b", "ss 0", "eo h").scene();
            assertThat(s.root().placedSurfaceCount()).isEqualTo(1);
            assertThat(read("vv 0 0 0 1 0 0", "so a", "ss 0", "eo").scene().root().placedSurfaceCount()).isEqualTo(1);
        }

        @Test
        void instancesComposeTheirTransformWithTheSurfaceTransform() {
            Scene s = read("vv 0 0 0 1 0 0", "tx 0 5 0", "io m", "ix", "so m", "tx 1 0 0", "ss 0", "eo h").scene();
            assertThat(s.root().instances()).hasSize(1);
            var inst = s.root().instances().get(0);
            assertThat(inst.transform()).isEqualTo(Affine.translation(0, 5, 0));
            Surface only = inst.model().surfaces().get(0);
            assertThat(inst.transform().times(only.transform()).applyToPoint(Vec3.ZERO)).isEqualTo(new Vec3(1, 5, 0));
        }

        @Test
        void instancesShareOneGroupPerModel() {
            Scene s = read("vv 0 0 0 1 0 0", "so m", "ss 0", "eo h", "io m", "io m", "io m").scene();
            assertThat(s.root().instances()).hasSize(3);
            assertThat(s.root().instances().get(0).model()).isSameAs(s.root().instances().get(2).model());
            assertThat(s.root().placedSurfaceCount()).isEqualTo(3);
        }

        @Test
        void nestedInstancesAndInstancingBeforeDefinition() {
            Scene s = read("vv 0 0 0 1 0 0", "io outer", "so outer", "io inner", "io inner", "eo h", "so inner", "ss 0",
                    "eo h").scene();
            assertThat(s.root().placedSurfaceCount()).isEqualTo(2);
        }

        @Test
        void modelErrors() {
            ReadResult r = read("vv 0 0 0 1 0 0", "eo", "so a", "so b", "io a", "io missing", "eo h", "io 9bad", "so a",
                    "eo h", "so open");
            assertThat(messages(r)).containsExactly(
                    "rts:2: error: eo without a matching so; line ignored",
                    "rts:4: error: so: model 'a' (line 3) is still open; models cannot be nested, line ignored",
                    "rts:5: error: io: instancing 'a' here makes a cycle (model 'a' would contain itself); line ignored",
                    "rts:6: error: io: no model named 'missing' is defined; line ignored",
                    "rts:8: warning: io: '9bad' is not a model name (a letter or _, then letters, digits, _ or -); line ignored",
                    "rts:9: error: so: model 'a' is already defined at line 3; this definition cannot be instanced by name",
                    "rts:11: error: model 'open' is not closed by 'eo' before the end of the input; it is closed there, visible");
        }

        @Test
        void longerCyclesAreFoundAndEverythingElseStays() {
            ReadResult r = read("vv 0 0 0 1 0 0", "so a", "ss 0", "io b", "eo h", "so b", "io c", "eo h", "so c", "io a",
                    "eo h", "io a");
            assertThat(r.diagnostics()).hasSize(1);
            assertThat(r.diagnostics().get(0).text()).contains("cycle");
            assertThat(r.scene().root().placedSurfaceCount()).isEqualTo(1);
        }

        @Test
        void anUnclosedModelIsClosedVisibleAtTheEnd() {
            ReadResult r = read("vv 0 0 0 1 0 0", "so m", "ss 0");
            assertThat(r.scene().root().placedSurfaceCount()).isEqualTo(1);
            assertThat(r.hasErrors()).isTrue();
        }

        @Test
        void namesMayUseLettersDigitsUnderscoreAndDash() {
            ReadResult r = read("vv 0 0 0 1 0 0", "so _a-1", "ss 0", "eo h", "io _a-1");
            assertThat(r.diagnostics()).isEmpty();
            assertThat(r.scene().root().placedSurfaceCount()).isEqualTo(1);
        }
    }

    @Nested
    class Rebase {
        @Test
        void rebaseShiftsLaterIndicesSoAnAppendedFileCountsFromZero() {
            // file 1: two vertices; file 2, behind "rv 0", refers to its own first vertex as 0
            ReadResult r = read("vv 9 9 9 1 0 0", "vv 8 8 8 1 0 0", "rv 0", "vv 0 0 -5 2 0 0", "ss 0", "cc 1",
                    "vv 0 0 5 0 0 -1");
            assertThat(r.diagnostics()).isEmpty();
            Sphere s = (Sphere) r.scene().root().surfaces().get(0);
            assertThat(s.vertex()).isEqualTo(2);
            assertThat(r.scene().camera().eye()).isEqualTo(new Vec3(0, 0, 5));
        }

        @Test
        void aLaterRebaseReplacesTheShiftAndNegativeResultsAreErrors() {
            ReadResult r = read("vv 0 0 0 1 0 0", "vv 1 0 0 1 0 0", "rv 5", "ss 5", "ss 4", "rv 2", "ss 1");
            assertThat(r.scene().root().surfaces()).extracting(x -> ((Sphere) x).vertex()).containsExactly(1, 1);
            // after "rv 5" (n = 2) written 5 is stored 2 (out of range: 2 vertices), 4 is stored 1;
            // after "rv 2" (n = 2) the shift is 0 again
            assertThat(messages(r)).containsExactly(
                    "rts:4: error: ss: vertex index 2 does not exist (the input has 2 vertices, 0..1); left out");
        }

        @Test
        void indicesShiftedBelowZeroAreErrors() {
            ReadResult r = read("vv 0 0 0 1 0 0", "rv 3", "ss 0", "pl 1 1", "cc 1", "cc 2");
            assertThat(r.diagnostics()).extracting(Diagnostic::line).containsExactly(3, 4, 5);
            assertThat(r.scene().camera().eye()).isEqualTo(Vec3.ZERO); // "cc 2" is vertex 0
            assertThat(messages(r).get(0)).isEqualTo("rts:3: error: ss: vertex index 0 is -2 after the rv rebase, below 0; line ignored");
        }
    }
}
