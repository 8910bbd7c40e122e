// The workbench's JSON API (docs/workbench.md): one request function that
// turns a 4xx/5xx answer into an Error carrying the server's message and
// problems, and counts the bytes received (for the page's performance figure).

export const received = { bytes: 0 };

export class ApiError extends Error {
  constructor(status, data) {
    super(data?.error ?? `HTTP ${status}`);
    this.status = status;
    this.problems = data?.problems ?? [];
  }
}

export async function request(method, url, body) {
  const response = await fetch(url, {
    method,
    headers: body === undefined ? {} : { 'Content-Type': 'application/json' },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const data = await answer(response);
  if (!response.ok) throw new ApiError(response.status, data);
  return data;
}

// A JSON answer's data; a body that is not JSON becomes the error message.
async function answer(response) {
  const text = await response.text();
  received.bytes += text.length;
  try {
    return text ? JSON.parse(text) : {};
  } catch {
    return { error: text };
  }
}

export const get = (url) => request('GET', url);
export const post = (url, body) => request('POST', url, body);

// GET of a ?format=f64 answer (docs/workbench.md): its JSON header and one
// Float64Array per column, read in place from the bytes, with no parsing.
export async function getColumns(url) {
  const response = await fetch(url);
  if (!response.ok) throw new ApiError(response.status, await answer(response));
  const buffer = await response.arrayBuffer();
  received.bytes += buffer.byteLength;
  const bytes = new Uint8Array(buffer);
  const start = bytes.indexOf(10) + 1;  // after the header's '\n', a multiple of 8
  const header = JSON.parse(new TextDecoder().decode(bytes.subarray(0, start)));
  const columns = header.columns.map((_, c) => new Float64Array(buffer, start + c * header.rows * 8, header.rows));
  return { header, columns };
}
