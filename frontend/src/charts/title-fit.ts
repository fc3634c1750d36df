// Server titles are written for a desktop chart; on a phone a long one ran past the chart's
// right edge and was clipped. The dashboard shortens a title (and its subtitle) that does not
// fit the chart's width to what fits, ending in "…", and the chart shows the full text on hover
// of the title. Only the view copy of the layout changes; the figure JSON stays the server's.

/** Width in px of `text` drawn at `fontPx` (the page measures with a canvas). */
export type MeasureText = (text: string, fontPx: number) => number;

const ELLIPSIS = "…";
/** plotly's default title font size when the layout gives none. */
const DEFAULT_TITLE_PX = 17;
/** Subtitles are drawn smaller (the server's shared layout sets 12 px). */
const DEFAULT_SUBTITLE_PX = 12;
/** Room left of and right of the title (plotly's title pad and the mode bar's edge). */
const SIDE_PADDING_PX = 16;

// A tag (<br>, <sup>…), an entity (&amp; &#37;) or one character: the units a title may be cut at.
const TOKEN = /<[^>]*>|&#?\w+;|[\s\S]/gu;

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === "object" && value !== null && !Array.isArray(value);
}

function decodeEntity(token: string): string {
  if (token === "&amp;") return "&";
  if (token === "&lt;") return "<";
  if (token === "&gt;") return ">";
  if (token === "&quot;") return '"';
  const numeric = /^&#(\d+);$/.exec(token);
  if (numeric?.[1] !== undefined) return String.fromCodePoint(Number(numeric[1]));
  return token;
}

/** The characters a title shows (its tags dropped, its entities decoded). */
export function visibleText(title: string): string {
  return (title.match(TOKEN) ?? [])
    .map((token) => (token.startsWith("<") ? (/^<br\s*\/?>$/i.test(token) ? " " : "") : token))
    .map((token) => (token.startsWith("&") ? decodeEntity(token) : token))
    .join("");
}

/**
 * `title` cut to fit `widthPx` at `fontPx`, ending in "…", or `title` itself when it fits. It is
 * cut between words where it can, never inside a tag or an entity.
 */
export function shortenedTitle(
  title: string,
  widthPx: number,
  fontPx: number,
  measure: MeasureText,
): string {
  const lines = title.split(/<br\s*\/?>/i);
  if (lines.length > 1) {
    return lines.map((line) => shortenedTitle(line, widthPx, fontPx, measure)).join("<br>");
  }
  if (measure(visibleText(title), fontPx) <= widthPx) return title;
  const tokens = title.match(TOKEN) ?? [];
  let kept = 0;
  let lastSpace = -1;
  for (let i = 1; i <= tokens.length; i += 1) {
    const candidate = visibleText(tokens.slice(0, i).join("")).trimEnd() + ELLIPSIS;
    if (measure(candidate, fontPx) > widthPx) break;
    kept = i;
    if (/^\s$/.test(tokens[i - 1] ?? "")) lastSpace = i - 1;
  }
  // A word cut in two reads worse than a shorter title, unless that would lose most of it.
  const end = lastSpace > kept / 2 ? lastSpace : kept;
  return tokens.slice(0, end).join("").trimEnd() + ELLIPSIS;
}

function fontSize(part: Record<string, unknown>, fallback: number): number {
  const font = part["font"];
  const size = isRecord(font) ? font["size"] : undefined;
  return typeof size === "number" && size > 0 ? size : fallback;
}

/** The full title and subtitle of a layout, as shown text, or null without a title. */
export function fullTitle(layout: Readonly<Record<string, unknown>>): string | null {
  const title = layout["title"];
  if (typeof title === "string") return visibleText(title);
  if (!isRecord(title) || typeof title["text"] !== "string") return null;
  const subtitle = isRecord(title["subtitle"]) ? title["subtitle"]["text"] : undefined;
  const main = visibleText(title["text"]);
  return typeof subtitle === "string" && subtitle !== ""
    ? `${main} — ${visibleText(subtitle)}`
    : main;
}

/**
 * A layout copy whose title and subtitle fit a chart `widthPx` wide (see the module comment).
 * A layout whose titles fit is returned as it was.
 */
export function withFittedTitle(
  layout: Readonly<Record<string, unknown>>,
  widthPx: number,
  measure: MeasureText,
): Readonly<Record<string, unknown>> {
  const raw = layout["title"];
  if (!(widthPx > 0) || raw === undefined) return layout;
  const title: Record<string, unknown> =
    typeof raw === "string" ? { text: raw } : { ...(isRecord(raw) ? raw : {}) };
  const room = widthPx - SIDE_PADDING_PX;
  let changed = false;
  if (typeof title["text"] === "string") {
    const text = shortenedTitle(title["text"], room, fontSize(title, DEFAULT_TITLE_PX), measure);
    changed ||= text !== title["text"];
    title["text"] = text;
  }
  const subtitle = title["subtitle"];
  if (isRecord(subtitle) && typeof subtitle["text"] === "string") {
    const size = fontSize(subtitle, DEFAULT_SUBTITLE_PX);
    const text = shortenedTitle(subtitle["text"], room, size, measure);
    changed ||= text !== subtitle["text"];
    title["subtitle"] = { ...subtitle, text };
  }
  return changed ? { ...layout, title } : layout;
}
