// The outcomes of a run that has ended, for a lesson step's `until: {metric: 'outcome', op: 'in', value: ENDED}`.
export const ENDED = ['success', 'censored'];
