package rt.parse;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;

/**
 * Splits a byte stream into lines and each line into fields, without a String per line:
 * fields are (start, end) offsets into a reused buffer. Lines end at LF; a CR before it is
 * dropped. Fields are separated by runs of spaces and tabs. Any byte is accepted, so binary
 * garbage becomes fields that fail to parse rather than a decoding error. Public for the
 * other line-based formats rt reads (the OBJ and MTL files of {@code rt.tools}).
 */
public final class LineTokenizer {
    /** Fields kept of one RTS line: no RTS line needs more; the rest are only counted. */
    private static final int MAX_FIELDS = 64;
    /** Bytes kept of one line: no RTS line needs more; the rest is skipped, so memory never grows with the text. */
    public static final int MAX_LINE = 1 << 20;

    private final InputStream in;
    private final byte[] chunk = new byte[1 << 16];
    private int chunkPos, chunkLen;
    private boolean eof;

    private byte[] line = new byte[256];
    /** The current line is line[lineFrom, lineFrom + lineLen): its own buffer (from 0) while streaming, or a loaded range. */
    private int lineFrom, lineLen;
    private byte[] own = line;
    private final int maxFields;
    private int[] starts, ends;
    private int fieldCount;
    private int extraFields; // fields beyond maxFields: counted, not stored
    private int lineNumber;
    private boolean overlong;

    LineTokenizer(InputStream in) { this(in, MAX_FIELDS); }

    /** A tokenizer for lines given one at a time ({@link #load}), keeping up to {@code maxFields} fields. */
    LineTokenizer(int maxFields) { this(InputStream.nullInputStream(), maxFields); }

    /** A tokenizer that keeps up to {@code maxFields} fields of a line (an OBJ face may have hundreds). */
    public LineTokenizer(InputStream in, int maxFields) {
        this.in = in;
        this.maxFields = maxFields;
        starts = new int[Math.min(maxFields, MAX_FIELDS)];
        ends = new int[starts.length];
    }

    /** Reads the next line; false at the end of the input. */
    public boolean next() throws IOException {
        line = own;
        lineFrom = 0;
        lineLen = 0;
        overlong = false;
        boolean sawBytes = false;
        while (true) {
            if (chunkPos == chunkLen && !fill()) {
                if (!sawBytes) return false; // the input ended with a line end, or is empty
                break;                       // a last line without a line end
            }
            sawBytes = true;
            int start = chunkPos, i = start;
            while (i < chunkLen && chunk[i] != '\n') i++;
            append(start, i);
            chunkPos = i < chunkLen ? i + 1 : chunkLen;
            if (i < chunkLen) break;
        }
        lineNumber++;
        split();
        return true;
    }

    private boolean fill() throws IOException {
        if (eof) return false;
        chunkLen = in.read(chunk, 0, chunk.length);
        chunkPos = 0;
        if (chunkLen <= 0) {
            chunkLen = 0;
            eof = true;
            return false;
        }
        return true;
    }

    /**
     * Makes b[start, end) (a line without its LF) the current line, numbered {@code lineNumber},
     * as {@link #next} would have read it: only its first {@link #MAX_LINE} bytes are kept
     * (then {@link #overlong}), a CR before the end is dropped, and it is split into fields.
     * The bytes are not copied: b must not change while the line is in use.
     */
    public void load(byte[] b, int start, int end, int lineNumber) {
        overlong = end - start > MAX_LINE;
        line = b;
        lineFrom = start;
        lineLen = overlong ? MAX_LINE : end - start;
        this.lineNumber = lineNumber;
        split();
    }

    private void append(int from, int to) {
        int n = Math.min(to - from, MAX_LINE - lineLen);
        if (n < to - from) overlong = true;
        if (lineLen + n > line.length) {
            byte[] bigger = new byte[Math.max(line.length * 2, lineLen + n)];
            System.arraycopy(line, 0, bigger, 0, lineLen);
            line = own = bigger;
        }
        System.arraycopy(chunk, from, line, lineLen, n);
        lineLen += n;
    }

    private void split() {
        if (lineLen > 0 && line[lineFrom + lineLen - 1] == '\r') lineLen--;
        fieldCount = 0;
        extraFields = 0;
        int i = lineFrom, end = lineFrom + lineLen;
        while (true) {
            while (i < end && (line[i] == ' ' || line[i] == '\t')) i++;
            if (i >= end) break;
            int s = i;
            while (i < end && line[i] != ' ' && line[i] != '\t') i++;
            if (fieldCount == starts.length && fieldCount < maxFields) {
                starts = java.util.Arrays.copyOf(starts, Math.min(maxFields, 2 * fieldCount));
                ends = java.util.Arrays.copyOf(ends, starts.length);
            }
            if (fieldCount < starts.length) {
                starts[fieldCount] = s;
                ends[fieldCount] = i;
                fieldCount++;
            } else {
                extraFields++;
            }
        }
    }

    public int lineNumber() { return lineNumber; }

    /** Whether the line was longer than {@link #MAX_LINE} bytes (only its start was kept). */
    public boolean overlong() { return overlong; }

    /** Number of fields on the line, the type field included. */
    public int fieldCount() { return fieldCount + extraFields; }

    /** Whether the line's text (after leading white space) starts with {@code ##}. */
    boolean isComment() {
        return fieldCount > 0 && ends[0] - starts[0] >= 2 && line[starts[0]] == '#' && line[starts[0] + 1] == '#';
    }

    /** Whether field f is exactly the two ASCII characters c0 c1. */
    boolean fieldIs(int f, char c0, char c1) {
        return ends[f] - starts[f] == 2 && line[starts[f]] == c0 && line[starts[f] + 1] == c1;
    }

    public int fieldLength(int f) { return ends[f] - starts[f]; }

    public byte byteAt(int f, int k) { return line[starts[f] + k]; }

    public String field(int f) {
        return new String(line, starts[f], ends[f] - starts[f], StandardCharsets.ISO_8859_1);
    }

    /** The line's text from field f to its last field, decoded as UTF-8 (a file or material name with spaces). */
    public String text(int f) {
        if (f >= fieldCount) return "";
        return new String(line, starts[f], ends[fieldCount - 1] - starts[f], StandardCharsets.UTF_8);
    }

    /** Field f made printable for a message: control and non-ASCII bytes as \xNN, long fields cut. */
    public String quoted(int f) {
        StringBuilder sb = new StringBuilder("'");
        int len = Math.min(ends[f] - starts[f], 40);
        for (int k = 0; k < len; k++) {
            int b = line[starts[f] + k] & 0xff;
            if (b >= 0x20 && b < 0x7f) sb.append((char) b);
            else sb.append(String.format("\\x%02X", b));
        }
        if (ends[f] - starts[f] > len) sb.append("...");
        return sb.append('\'').toString();
    }

    /**
     * Field f as a finite decimal number (optional sign, digits with an optional fraction,
     * optional exponent), or NaN when it is not one: {@link Decimal#parse}.
     */
    public double number(int f) { return Decimal.parse(line, starts[f], ends[f]); }

    /**
     * Field f as a non-negative integer (optional '+', digits), or −1 when it is not one.
     * Values beyond {@link Long#MAX_VALUE} saturate there.
     */
    public long nonNegativeInteger(int f) { return Decimal.nonNegativeInteger(line, starts[f], ends[f]); }
}
