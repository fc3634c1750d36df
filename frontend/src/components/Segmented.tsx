export interface Segment<T> {
  readonly value: T;
  readonly label: string;
  readonly testId: string;
}

interface SegmentedProps<T> {
  /** What the choice is about, for a screen reader. */
  readonly label: string;
  readonly value: T;
  readonly segments: readonly Segment<T>[];
  readonly onChange: (value: T) => void;
}

/** A choice among a few views or kinds, as a row of tabs; the chosen one is highlighted. */
export function Segmented<T>({ label, value, segments, onChange }: SegmentedProps<T>) {
  return (
    <div class="segmented" role="tablist" aria-label={label}>
      {segments.map((segment) => (
        <button
          key={segment.testId}
          type="button"
          role="tab"
          aria-selected={value === segment.value}
          class={value === segment.value ? "segment active" : "segment"}
          data-testid={segment.testId}
          onClick={() => onChange(segment.value)}
        >
          {segment.label}
        </button>
      ))}
    </div>
  );
}
