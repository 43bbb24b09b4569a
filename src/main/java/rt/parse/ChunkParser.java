package rt.parse;

import java.util.Arrays;

/**
 * Parses one chunk of the input (whole lines) without any reader state, so that chunks can
 * be parsed on several threads at once; {@link SceneReader} then takes the results in input
 * order ({@link SceneReader#merge}).
 *
 * <p>Only the two line types that make up nearly all of a big scene are parsed here, and only
 * in their plain form: {@code vv} with six numbers and {@code ts} with three indices that fit
 * an int, nothing else on the line. Such a line carries no state and needs no message: a
 * vertex is six doubles wherever it stands (its number is its place in the input, known once
 * the chunks before it are counted), and a triangle's indices are stored as written (the
 * {@code rv} shift, the model it belongs to, its CMT and material are the merge's). Every
 * other line — state lines, comments aside, and any {@code vv}/{@code ts} line that is not
 * plain, so every line that may need a message — is kept as bytes and read by the scene
 * reader's own line code at its place in the order, so its meaning and messages are exactly
 * the line-by-line reader's.
 *
 * <p>Results: the vertices and triangles in order, and a list of events saying how they
 * interleave with the other lines ({@link #events}: runs of vertices, runs of triangles, one
 * other line).
 */
final class ChunkParser {
    static final int VERTICES = 0, TRIANGLES = 1, OTHER = 2;

    /** Lines in the chunk. */
    int lines;
    /** Six doubles per vertex. */
    double[] vertices = new double[6 * 1024];
    int vertexCount;
    /** Three written indices per triangle, and its line within the chunk (1-based). */
    int[] corners = new int[3 * 1024], triangleLines = new int[1024];
    int triangleCount;
    /** Per event: kind in the low 2 bits, the run's length (1 for an other line) above. */
    int[] events = new int[64];
    int eventCount;
    /** The other lines' bytes, one after another, with each one's range and line within the chunk. */
    byte[] otherBytes = new byte[256];
    int otherLength;
    int[] otherStart = new int[16], otherEnd = new int[16], otherLine = new int[16];
    int otherCount;

    /** Empties the results, keeping the arrays for the next chunk. */
    void clear() {
        lines = vertexCount = triangleCount = eventCount = otherLength = otherCount = 0;
    }

    /**
     * Parses the lines of b[0, length): each ends with LF, except the input's last line,
     * which may end with the chunk.
     */
    void parse(byte[] b, int length) {
        clear();
        int p = 0, line = 0;
        while (p < length) {
            int s = p, e = s;
            while (e < length && b[e] != '\n') e++;
            p = e + 1;
            line++;
            if (e - s > LineTokenizer.MAX_LINE) {
                other(b, s, e, line);
                continue;
            }
            int end = e > s && b[e - 1] == '\r' ? e - 1 : e;
            int q = s;
            while (q < end && (b[q] == ' ' || b[q] == '\t')) q++;
            if (q == end) continue; // an empty line
            if (q + 2 < end && (b[q + 2] == ' ' || b[q + 2] == '\t')) {
                byte c0 = b[q], c1 = b[q + 1];
                if (c0 == 'v' && c1 == 'v') {
                    if (vertex(b, q + 3, end)) continue;
                } else if (c0 == 't' && c1 == 's') {
                    if (triangle(b, q + 3, end, line)) continue;
                }
            }
            if (b[q] == '#' && q + 1 < end && b[q + 1] == '#') continue; // a comment
            other(b, s, e, line);
        }
        lines = line;
    }

    private static boolean separator(byte c) { return c == ' ' || c == '\t'; }

    /** Six numbers and nothing else from q on: one vertex, or false (nothing kept). */
    private boolean vertex(byte[] b, int q, int end) {
        if (vertices.length < 6 * vertexCount + 6) vertices = Arrays.copyOf(vertices, 2 * vertices.length);
        double[] v = vertices;
        int o = 6 * vertexCount;
        for (int k = 0; k < 6; k++) {
            while (q < end && separator(b[q])) q++;
            if (q == end) return false;
            // the common form, decimal digits with an optional fraction, read in the same pass
            // that finds the field's end; any other field goes to Decimal.parse whole
            int s = q;
            boolean negative = b[q] == '-';
            if (negative || b[q] == '+') q++;
            long mantissa = 0;
            int digits = 0, significant = 0, fraction = 0;
            boolean seenDot = false;
            for (; q < end; q++) {
                int d = b[q] - '0';
                if (d >= 0 && d <= 9) {
                    digits++;
                    if (seenDot) fraction++;
                    if (mantissa != 0 || d != 0) significant++;
                    if (significant <= 15) mantissa = mantissa * 10 + d;
                } else if (d == '.' - '0' && !seenDot) {
                    seenDot = true;
                } else {
                    break;
                }
            }
            double x;
            if (q < end && !separator(b[q])) { // an exponent, or not a number
                while (q < end && !separator(b[q])) q++;
                x = Decimal.parse(b, s, q);
            } else if (digits > 0 && significant <= 15 && fraction <= 22) {
                x = mantissa / Decimal.POWERS_OF_TEN[fraction]; // Decimal.parse's fast path, the same operands
                if (negative) x = -x;
            } else {
                x = Decimal.parse(b, s, q);
            }
            if (x != x) return false;
            v[o + k] = x;
        }
        while (q < end && separator(b[q])) q++;
        if (q != end) return false;
        vertexCount++;
        run(VERTICES);
        return true;
    }

    /** Three indices (each below 2³¹) and nothing else from q on: one triangle, or false (nothing kept). */
    private boolean triangle(byte[] b, int q, int end, int line) {
        if (corners.length < 3 * triangleCount + 3) {
            corners = Arrays.copyOf(corners, 2 * corners.length);
            triangleLines = Arrays.copyOf(triangleLines, corners.length / 3);
        }
        int o = 3 * triangleCount;
        for (int k = 0; k < 3; k++) {
            while (q < end && separator(b[q])) q++;
            if (q < end && b[q] == '+') q++;
            int s = q;
            long i = 0;
            for (; q < end; q++) {
                int d = b[q] - '0';
                if (d < 0 || d > 9) break;
                i = i * 10 + d;
                if (q - s >= 10) return false; // more than ten digits: the line reader decides
            }
            if (q == s || (q < end && !separator(b[q])) || i > Integer.MAX_VALUE) return false;
            corners[o + k] = (int) i;
        }
        while (q < end && separator(b[q])) q++;
        if (q != end) return false;
        triangleLines[triangleCount++] = line;
        run(TRIANGLES);
        return true;
    }

    /** One more of kind (VERTICES or TRIANGLES): lengthens the last event if it is a run of that kind. */
    private void run(int kind) {
        if (eventCount > 0 && (events[eventCount - 1] & 3) == kind) {
            events[eventCount - 1] += 4;
            return;
        }
        event(kind | 4);
    }

    private void event(int e) {
        if (eventCount == events.length) events = Arrays.copyOf(events, 2 * eventCount);
        events[eventCount++] = e;
    }

    /** Keeps line b[s, e) (without its LF) for the scene reader. */
    private void other(byte[] b, int s, int e, int line) {
        int n = e - s;
        if (otherBytes.length < otherLength + n) otherBytes = Arrays.copyOf(otherBytes, Math.max(2 * otherBytes.length, otherLength + n));
        System.arraycopy(b, s, otherBytes, otherLength, n);
        if (otherCount == otherStart.length) {
            otherStart = Arrays.copyOf(otherStart, 2 * otherCount);
            otherEnd = Arrays.copyOf(otherEnd, 2 * otherCount);
            otherLine = Arrays.copyOf(otherLine, 2 * otherCount);
        }
        otherStart[otherCount] = otherLength;
        otherEnd[otherCount] = otherLength + n;
        otherLine[otherCount++] = line;
        otherLength += n;
        event(OTHER | 4);
    }
}
