-- tgac's language server in Neovim (0.7 or later): `.ddl`, `.pdl` and `.plan`
-- files get the filetype `ddl` and a client of `tgac lsp` (diagnostics as you type,
-- hover, go to definition, references, rename, outline, completion, formatting,
-- quick fixes, and :TgacSolve for nature's counter-play on a plan).
--
-- Put this file on your 'runtimepath' (for example ~/.config/nvim/lua/tgac.lua)
-- and add to init.lua:
--
--   require('tgac').setup()                       -- `tgac` on $PATH
--   require('tgac').setup({ cmd = { '/path/to/tgac', 'lsp' } })
local M = {}

M.cmd = { 'tgac', 'lsp' }

-- Starts (or reuses) the client for `buf` and attaches it; returns its id.
function M.attach(buf)
  local name = vim.api.nvim_buf_get_name(buf)
  local root = vim.fn.fnamemodify(name, ':p:h')
  if vim.lsp.start then -- Neovim 0.8 and later
    return vim.lsp.start({ name = 'tgac', cmd = M.cmd, root_dir = root }, { bufnr = buf })
  end
  if not M.client or vim.lsp.client_is_stopped(M.client) then
    M.client = vim.lsp.start_client({ name = 'tgac', cmd = M.cmd, root_dir = root })
  end
  vim.lsp.buf_attach_client(buf, M.client)
  return M.client
end

-- Asks the server to solve the plan of the current buffer: nature's counter-play,
-- when the plan is not controllable, appears as diagnostics on its tokens.
function M.solve()
  local params = { command = 'tgac.solve', arguments = { vim.uri_from_bufnr(0) } }
  vim.lsp.buf_request(0, 'workspace/executeCommand', params, function(err, result)
    if err then
      vim.notify('tgac solve: ' .. err.message, vim.log.levels.ERROR)
    elseif result then
      vim.notify('tgac solve: ' .. result.summary)
    end
  end)
end

function M.setup(opts)
  opts = opts or {}
  M.cmd = opts.cmd or M.cmd
  local group = vim.api.nvim_create_augroup('tgac', { clear = true })
  vim.api.nvim_create_autocmd({ 'BufRead', 'BufNewFile' }, {
    group = group,
    pattern = { '*.ddl', '*.pdl', '*.plan' },
    command = 'setfiletype ddl',
  })
  vim.api.nvim_create_autocmd('FileType', {
    group = group,
    pattern = 'ddl',
    callback = function(args)
      M.attach(args.buf)
    end,
  })
  vim.api.nvim_create_user_command('TgacSolve', M.solve, {})
end

return M
