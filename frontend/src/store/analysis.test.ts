// The dynamics in the store: POST /analysis of the drawing with the tab's settings, stale answers,
// cancel, errors, and the selected mode's shape as marks for the canvas's shafts.
import { describe, expect, it, vi } from 'vitest';
import { ApiError } from '../api/client';
import { defaultShift } from '../model/analysis';
import { modelKey } from '../model/document';
import { pendingKey } from '../model/inputs';
import { example } from '../model/testing';
import type { AnalysisAnswer, AnalysisRequest } from '../model/types';
import { answerLater, editorSetup, eightSpeed, fakeAnalysisAnswer, fakeApi, fakeTimersInEachTest } from './testing';

const setup = (api = fakeApi()) => editorSetup({ api });

fakeTimersInEachTest();

describe('analysis in the store', () => {
  it('posts the drawing with the settings; the answer belongs to its model and settings', async () => {
    const { s, api } = setup();
    s().loadDocument(example('paper_fig3'));
    s().setAnalysisOptions({ timeKind: 'impulse', timeEnd: 2 });
    await s().runAnalysis();
    const request = vi.mocked(api.analysis).mock.calls[0]?.[0];
    expect(request?.topology).toEqual(s().history.present);
    expect(request?.time_response).toEqual({ kind: 'impulse', input: 'T_engine', t_end: 2 });
    expect(request?.shift).toBeNull();
    const a = s().analysis;
    expect(a.status).toBe('done');
    expect(a.answer?.modes).toHaveLength(2);
    expect(a.answerModel).toBe(modelKey(s().history.present));
    expect(a.answerDoc).toBe(s().history.present);
  });

  it('shows while running, and a cancel keeps the previous answer', async () => {
    const api = fakeApi();
    const { s } = setup(api);
    s().loadDocument(example('paper_fig3'));
    await s().runAnalysis();
    const first = s().analysis.answer;
    api.analysis = vi.fn((_r: AnalysisRequest, signal?: AbortSignal) => answerLater<AnalysisAnswer>(signal));
    const running = s().runAnalysis();
    expect(s().analysis.status).toBe('running');
    expect(s().analysis.startedAt).toBeTypeOf('number');
    s().cancelAnalysis();
    await running;
    expect(s().analysis.status).toBe('done');
    expect(s().analysis.answer).toBe(first);
    expect(s().analysis.notice).toMatch(/cancelled/);
  });

  it('a cancel without a previous answer is idle again', async () => {
    const api = fakeApi({
      analysis: vi.fn((_r: AnalysisRequest, signal?: AbortSignal) => answerLater<AnalysisAnswer>(signal)),
    });
    const { s } = setup(api);
    s().loadDocument(example('paper_fig3'));
    const running = s().runAnalysis();
    s().cancelAnalysis();
    await running;
    expect(s().analysis).toEqual({
      status: 'idle',
      notice: 'Analysis cancelled.',
      cancelledModel: modelKey(s().history.present),
    });
  });

  it('errors are explained like compute errors, with their diagnostics', async () => {
    const diagnostic = { code: 'missing_port' as const, severity: 'error' as const, message: 'not wired', components: ['w1'], path: '/components/0' };
    const api = fakeApi({
      analysis: vi.fn(() =>
        Promise.reject(
          new ApiError({
            kind: 'http',
            status: 422,
            body: { code: 'invalid_topology', message: 'bad', errors: [diagnostic], warnings: [] },
          }),
        ),
      ),
    });
    const { s } = setup(api);
    s().loadDocument(example('paper_fig3'));
    await s().runAnalysis();
    const a = s().analysis;
    expect(a.status).toBe('error');
    expect(a.error?.title).toBe('The drivetrain cannot be computed yet');
    expect(a.error?.diagnostics).toEqual([diagnostic]);
    expect(a.errorDoc).toBe(s().history.present);
  });

  it('settings that cannot be sent are an error without a request', async () => {
    const { s, api } = setup();
    s().loadDocument(eightSpeed());
    s().setAnalysisOptions({ shift: { ...defaultShift(s().history.present), tEnd: 0.2 } });
    await s().runAnalysis();
    expect(api.analysis).not.toHaveBeenCalled();
    expect(s().analysis.status).toBe('error');
    expect(s().analysis.error?.message).toMatch(/ends before its last row/);
  });

  it('a shift of the shift table: its events come back', async () => {
    const { s, api } = setup();
    s().loadDocument(eightSpeed());
    s().setAnalysisOptions({ shift: defaultShift(s().history.present) });
    await s().runAnalysis();
    expect(vi.mocked(api.analysis).mock.calls[0]?.[0].shift?.sequence).toEqual([
      { time: 0, mode: '1' },
      { time: 0.5, mode: '2' },
    ]);
    expect(s().analysis.answer?.shift?.events.map((e) => [e.time, e.from, e.to, e.energy_lost_j])).toEqual([[0.5, '1', '2', 5]]);
  });

  it('selecting a mode gives its marks to the shafts; again, none; a changed model drops them', async () => {
    const { s } = setup();
    s().loadDocument(example('paper_fig3'));
    await s().runAnalysis();
    s().selectAnalysisMode(1);
    expect(s().analysisView.selectedMode).toBe(1);
    expect(s().analysisView.marks?.fs).toEqual({ amplitude: 1, phase: 0, dominant: true });
    expect(s().analysisView.marks?.w1?.dominant).toBe(false);
    expect(s().analysisView.marks?.w1?.amplitude).toBeGreaterThan(0);
    s().setAnalysisAnimate(true);
    expect(s().analysisView.animate).toBe(true);
    s().selectAnalysisMode(1);
    expect(s().analysisView).toEqual({ selectedMode: null, animate: true, marks: null });

    s().selectAnalysisMode(1);
    // a new name is no change of the model: the marks stay
    s().setMeta({ name: 'renamed' });
    expect(s().analysisView.marks).not.toBeNull();
    // a change of the model drops them
    s().updateComponent('fs', (c) => (c.type === 'flexible_shaft' ? { ...c, stiffness: 1234 } : c));
    expect(s().analysisView.marks).toBeNull();
    expect(s().analysisView.selectedMode).toBeNull();
    // the stale answer's modes are not drawn on the changed drawing
    s().selectAnalysisMode(1);
    expect(s().analysisView.marks).toBeNull();
  });

  it('a new answer keeps the selected mode when it has it; a new drawing resets the analysis', async () => {
    const { s, api } = setup();
    s().loadDocument(example('paper_fig3'));
    await s().runAnalysis();
    s().selectAnalysisMode(1);
    await s().runAnalysis();
    expect(s().analysisView.selectedMode).toBe(1);
    api.analysis = vi.fn((r: AnalysisRequest) => Promise.resolve({ ...fakeAnalysisAnswer(r), modes: [] }));
    await s().runAnalysis();
    expect(s().analysisView.selectedMode).toBeNull();
    s().selectAnalysisMode(0);
    expect(s().analysisView.marks).toBeNull();
    s().loadDocument(eightSpeed());
    expect(s().analysis).toEqual({ status: 'idle' });
  });

  it('refuses while the inspector has a value it does not accept', async () => {
    const { s, api } = setup();
    s().loadDocument(example('paper_fig3'));
    const abc = {
      component: 'w1',
      path: 'inertia',
      part: 'value' as const,
      label: 'Inertia value',
      text: 'abc',
      message: 'Enter a number, e.g. 0.25 or 1e-3.',
    };
    s().setPendingInput(pendingKey('w1', 'inertia', 'value'), abc);
    await s().runAnalysis();
    expect(api.analysis).not.toHaveBeenCalled();
    expect(s().message?.text).toMatch(/Not analysed/);
  });
});
