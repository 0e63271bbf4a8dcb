// The pcmdm serve HTTP API (docs/SERVE.md): JSON in, JSON out, errors as {"error": "..."}.

export class ApiError extends Error {
  constructor(status, message) {
    super(message);
    this.status = status;
  }
}

async function request(method, path, body) {
  const init = { method, headers: {} };
  if (body !== undefined) {
    init.headers['Content-Type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  let response;
  try {
    response = await fetch(path, init);
  } catch (e) {
    throw new ApiError(0, `the server cannot be reached (${e.message})`);
  }
  const text = await response.text();
  let json = null;
  try {
    json = JSON.parse(text);
  } catch (e) {
    json = null;
  }
  if (!response.ok) throw new ApiError(response.status, (json && json.error) || `HTTP ${response.status}`);
  return json;
}

export const getModel = () => request('GET', '/api/model');
export const createSession = (settings) => request('POST', '/api/sessions', settings);
export const getSession = (id) => request('GET', `/api/sessions/${id}`);
export const appendPrompt = (id, text, seconds) => request('POST', `/api/sessions/${id}/prompts`, { text, seconds });
export const bvhUrl = (id) => `/api/sessions/${id}/bvh`;
export const glbUrl = (id) => `/api/sessions/${id}/glb`;

// Progress of a session's generations: onEvent(name, data) for queued / progress / segment / error.
export function followEvents(id, onEvent) {
  const source = new EventSource(`/api/sessions/${id}/events`);
  for (const name of ['queued', 'progress', 'segment', 'error']) {
    source.addEventListener(name, (e) => {
      if (e.data) onEvent(name, JSON.parse(e.data));
    });
  }
  return source;
}
